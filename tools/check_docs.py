"""The manual's links hold and its pages state what is.

Every relative link in the Markdown pages names a file that exists (and a
heading that exists, for #anchors), and every file under docs/ is linked from
some page, so nothing there is an orphan. And no page reads like a lab
notebook: no tracker issue numbers, no dates or words of who measured a figure
when, no before/after narratives. That history belongs in CHANGELOG.md and
the commit bodies, which are not checked.

    /usr/bin/python3 tools/check_docs.py [REPO_ROOT]
    /usr/bin/python3 tools/check_docs.py --pages FILE...   # generated reports

Prints each problem and exits 1 when there is any.
"""
import os
import re
import sys

# What a page that states what is never says, each with the reason printed.
NARRATIVE = [
    (re.compile(r'\bissues?\s*#?\d+|#\d{1,3}\b|\bissue-\d+', re.I),
     'a tracker issue number'),
    (re.compile(r'\b(the|this|that|an?) issue(\'s)?\b', re.I), 'a word of the tracker'),
    (re.compile(r'\b(19|20)\d\d-[01]\d-[0-3]\d\b'), 'a date'),
    (re.compile(r'\b(morning|evening|yesterday|tonight|last night|'
                r'(same|faster|slower|another|that|one) day|'
                r'(this|last|earlier|previous|next) session|'
                r'(we|I|who) measured|measured by)\b', re.I),
     'a word of who measured when'),
    (re.compile(r'\b(before|until) the [\w\s,.-]{0,60}?\b(change|fix|rewrite|commit|'
                r'refactor|patch)\b|\bused to\b|\bno longer\b|\bpreviously\b|\bformerly\b|'
                r'\b(its|the) first run\b|\bhas since\b|\bnow (is|are|runs|takes|gives|reads)\b',
                re.I), 'a before/after narrative'),
    (re.compile(r'\((was|were)\b|\b(was|were) \d[\d,.]* (before|then)\b|'
                r'\b(before)\s*\|\s*(after)\b', re.I), 'a before/after figure'),
]

LINK = re.compile(r'!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)\)')


def slug(heading):
    """GitHub's anchor for a heading."""
    text = heading.strip().lower().replace('`', '')
    text = re.sub(r'[^\w\- ]', '', text)
    return text.replace(' ', '-')


def anchors(path):
    found, seen = set(), {}
    fence = False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'):
            fence = not fence
        m = re.match(r'^(#{1,6}) (.*)', line)
        if m and not fence:
            s = slug(m.group(2))
            n = seen.get(s, 0)
            seen[s] = n + 1
            found.add(s if n == 0 else f'{s}-{n}')
    return found


def pages(root):
    for top in ('README.md', 'CONTRIBUTING.md'):
        if os.path.exists(os.path.join(root, top)):
            yield top
    for base in ('docs', 'tests', 'bench', 'studies', 'tools', 'cases'):
        for folder, _, files in os.walk(os.path.join(root, base)):
            for f in sorted(files):
                if f.endswith('.md'):
                    yield os.path.relpath(os.path.join(folder, f), root)


def narrative(page, text):
    """Each line of prose (code blocks and inline code left out) that tells history."""
    found = []
    fence = False
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith('```'):
            fence = not fence
            continue
        if fence:
            continue
        prose = re.sub(r'`[^`]*`', '', line)
        for pattern, why in NARRATIVE:
            m = pattern.search(prose)
            if m:
                found.append(f'{page}:{number}: {why}: "{m.group(0)}"')
    return found


def main(root):
    problems, linked = [], set()
    for page in pages(root):
        text = open(os.path.join(root, page), encoding='utf-8').read()
        problems += narrative(page, text)
        text = re.sub(r'```.*?```', '', text, flags=re.S)
        for target in LINK.findall(text):
            if re.match(r'^[a-z]+:', target):
                continue  # a web address
            path, _, anchor = target.partition('#')
            full = os.path.normpath(os.path.join(root, os.path.dirname(page), path)) if path \
                else os.path.join(root, page)
            if not os.path.exists(full):
                problems.append(f'{page}: link to a missing file: {target}')
                continue
            linked.add(os.path.relpath(full, root))
            if anchor and full.endswith('.md') and anchor not in anchors(full):
                problems.append(f'{page}: link to a missing heading: {target}')
    for folder, _, files in os.walk(os.path.join(root, 'docs')):
        for f in files:
            rel = os.path.relpath(os.path.join(folder, f), root)
            if rel not in linked:
                problems.append(f'{rel}: linked from no page (an orphan)')
    for p in sorted(problems):
        print(p)
    print(f'check_docs: {len(problems)} problem(s)')
    return 1 if problems else 0


def check_pages(files):
    problems = []
    for f in files:
        problems += narrative(f, open(f, encoding='utf-8').read())
    for p in problems:
        print(p)
    print(f'check_docs: {len(problems)} problem(s) in {len(files)} page(s)')
    return 1 if problems else 0


if __name__ == '__main__':
    if len(sys.argv) > 1 and sys.argv[1] == '--pages':
        sys.exit(check_pages(sys.argv[2:]))
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else '.'))
