"""The manual's links hold: every relative link in the Markdown pages names a
file that exists (and a heading that exists, for #anchors), and every file
under docs/ is linked from some page, so nothing there is an orphan.

    /usr/bin/python3 tools/check_docs.py [REPO_ROOT]

Prints each broken link and orphan and exits 1 when there is any.
"""
import os
import re
import sys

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


def main(root):
    problems, linked = [], set()
    for page in pages(root):
        text = open(os.path.join(root, page), encoding='utf-8').read()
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


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else '.'))
