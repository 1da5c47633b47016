"""The modules' layering holds: a file in src/MODULE includes only headers of
the modules MODULE is built on, as CMakeLists.txt links them

    core <- flow, particles <- coupling <- app

    /usr/bin/python3 tools/check_layers.py [REPO_ROOT]

Prints each include that crosses a layer the wrong way and exits 1 when there
is any; `make lint` runs it, and tests/integration/test_docs.sh checks that it
catches one.
"""
import os
import re
import sys

# What each module may include besides itself: the link lines of CMakeLists.txt.
ALLOWED = {
    'core': set(),
    'flow': {'core'},
    'particles': {'core'},
    'coupling': {'core', 'flow', 'particles'},
    'app': {'core', 'flow', 'particles', 'coupling'},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"')


def main(root):
    problems = []
    for module, allowed in ALLOWED.items():
        folder = os.path.join(root, 'src', module)
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith(('.cpp', '.hpp')):
                continue
            path = os.path.join(folder, name)
            for number, line in enumerate(open(path, encoding='utf-8'), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in ALLOWED and m.group(1) != module \
                        and m.group(1) not in allowed:
                    problems.append(f'src/{module}/{name}:{number}: {module} includes '
                                    f'{m.group(1)}, which it is not built on')
    for p in problems:
        print(p)
    print(f'check_layers: {len(problems)} include(s) against the layering')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else '.'))
