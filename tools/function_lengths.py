"""Lengths of the function bodies in C++ sources, longest first.

A brace-matching reader (no parser): a body is a `{` that follows a `)` (with
qualifiers such as const/override/noexcept between) at the outermost level of
a namespace or class, up to its matching `}`. Lambdas and blocks inside a body
count towards it. Usage:
    /usr/bin/python3 tools/function_lengths.py [--max N] FILE...
exits 1 when a function is longer than N lines (default: report only).
"""
import re
import sys


def strip(text):
    """Comments and string/char literals blanked, line breaks kept."""
    out = re.sub(r'//[^\n]*', '', text)
    out = re.sub(r'/\*.*?\*/', lambda m: '\n' * m.group(0).count('\n'), out, flags=re.S)
    out = re.sub(r'R"\((.*?)\)"', lambda m: '""' + '\n' * m.group(0).count('\n'), out, flags=re.S)
    out = re.sub(r'"(\\.|[^"\\\n])*"', '""', out)
    out = re.sub(r"'(\\.|[^'\\\n])*'", "''", out)
    return out


def functions(path):
    text = strip(open(path, encoding='utf-8').read())
    results = []
    depth_kinds = []  # 'scope' (namespace/class/struct/enum/extern) or 'body'
    i, line = 0, 1
    header_start = 0
    while i < len(text):
        c = text[i]
        if c == '\n':
            line += 1
        elif c == '{':
            in_body = 'body' in depth_kinds
            before = text[header_start:i]
            is_function = (not in_body and re.search(
                r'\)\s*(const|override|noexcept|final|mutable|->\s*[\w:<>,\s*&]+|\s)*'
                r'(:\s*[^;{]*)?$', before, flags=re.S) and not re.search(
                    r'\b(namespace|class|struct|enum|union)\b[^;()]*$', before))
            if is_function:
                name = re.findall(r'([~\w:]+)\s*\(', before)
                depth_kinds.append('body')
                results.append([name[0] if name else '?', line, None])
            else:
                depth_kinds.append('body' if in_body else 'scope')
            header_start = i + 1
        elif c == '}':
            kind = depth_kinds.pop() if depth_kinds else 'scope'
            if kind == 'body' and 'body' not in depth_kinds:
                results[-1][2] = line
            header_start = i + 1
        elif c == ';' and 'body' not in depth_kinds:
            header_start = i + 1
        i += 1
    return [(n, a, b - a + 1) for n, a, b in results if b is not None]


def main(argv):
    limit = None
    if len(argv) > 1 and argv[0] == '--max':
        limit, argv = int(argv[1]), argv[2:]
    rows = []
    for path in argv:
        rows += [(length, path, line, name) for name, line, length in functions(path)]
    rows.sort(reverse=True)
    too_long = [r for r in rows if limit is not None and r[0] > limit]
    for length, path, line, name in (too_long if limit is not None else rows[:20]):
        print(f'{length:5d}  {path}:{line}  {name}')
    return 1 if too_long else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
