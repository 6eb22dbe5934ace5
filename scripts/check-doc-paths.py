#!/usr/bin/env python3
"""Fails when a doc or a comment names a repository path that does not exist.

Scans the Markdown pages of the tree, and the comments of its sources outside tests/ (C++,
CMake, shell, Python: the lines that are comments), for words that start with one of the
repository's top-level folders (`plant/model/robot_model.h`, `scripts/plot/`) and checks
that each names a file or folder of the tree. Words with a placeholder (NAME, DIR, <...>, *,
{...}) or a variable (${...}, $VAR) are not paths of the tree and are skipped, as are paths
inside other projects (three.js's examples/js/) and everything below a build folder. The
tests' sources are left out: their paths are test data. Usage: check-doc-paths.py [ROOT] (default: this script's repository).
Prints every missing path with the file and line that names it; exits 1 if there is one.
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), '..'))
TOP = ('framework', 'plant', 'blocks', 'diagrams', 'cli', 'python', 'robots', 'scenarios',
       'examples', 'docs', 'benchmarks', 'scripts', 'tests', 'cmake')
SOURCES = ('.h', '.cc', '.txt', '.cmake', '.sh', '.py', '.in')
COMMENT = re.compile(r'^\s*(//|#)')
EXTERNAL = ('examples/js/',)  # three.js's folders (Debian's libjs-three), not ours
SKIPPED_DIRS = ('.git', 'corpus', '__pycache__')
# A path: a top-level folder, then names of letters, digits, '_', '-', '.' and '/'.
PATH = re.compile(r'(?<![\w./$-])((?:' + '|'.join(TOP) + r')/[\w./-]*)')
PLACEHOLDER = re.compile(r'[A-Z]{2,}|[<>*{}$]')


def scanned_files():
    for directory, subdirs, files in os.walk(ROOT):
        relative = os.path.relpath(directory, ROOT)
        subdirs[:] = [d for d in subdirs
                      if d not in SKIPPED_DIRS and not (relative == '.' and d.startswith('build'))
                      and d != 'out']
        for name in files:
            source = name.endswith(SOURCES) or name == 'run'
            if name.endswith('.md') or (source and relative.split(os.sep)[0] != 'tests'):
                yield os.path.join(directory, name), not name.endswith('.md')


def missing_paths(path, comments_only):
    with open(path, encoding='utf-8', errors='replace') as text:
        for number, line in enumerate(text, 1):
            if comments_only and not COMMENT.match(line):
                continue
            for match in PATH.finditer(line):
                word = match.group(1).rstrip('.-')
                end = match.end(1)
                if (PLACEHOLDER.search(word) or line[end:end + 1] in ('<', '*', '{', '$')
                        or word.startswith(EXTERNAL)):
                    continue
                if not os.path.exists(os.path.join(ROOT, word)):
                    yield number, word


def main():
    problems = []
    for path, comments_only in sorted(scanned_files()):
        for number, word in missing_paths(path, comments_only):
            problems.append(f'{os.path.relpath(path, ROOT)}:{number}: names {word}, '
                            'which is not in the repository')
    for problem in problems:
        print(problem)
    print(f'{len(problems)} missing paths' if problems else 'every named path exists')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
