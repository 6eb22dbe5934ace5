#!/usr/bin/env python3
"""Fails when an include of the libraries or the CLI breaks the layering (docs/design.md).

Units: framework, cli, and each subfolder of plant/, blocks/ and diagrams/ (their top-level
files are a unit of their own: `plant`, `blocks`, `diagrams`). Layers, lowest first:
framework, plant, blocks, diagrams, cli. An include of the project's own header may point
down a layer, never up; between the units of one layer only the edges of ALLOWED may be
taken (a sibling a unit does not need stays out of reach); and the headers and sources
include one another without a cycle (a file-level check). Usage: check-includes.py [ROOT].
Prints every offence with the file and line; exits 1 if there is one.
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), '..'))
LAYERS = ('framework', 'plant', 'blocks', 'diagrams', 'cli')
# Edges between units of one layer (unit -> the siblings it may include).
ALLOWED = {
    'plant': {'plant/model', 'plant/simbody', 'plant/mujoco'},
    'plant/urdf': {'plant/model'},
    'plant/simbody': {'plant', 'plant/model'},
    'plant/mujoco': {'plant', 'plant/model'},
    'blocks': set(),
    'blocks/trajectory': {'blocks'},
    'blocks/control': {'blocks'},
    'blocks/estimation': set(),
    'blocks/diagnostics': set(),
    'diagrams/yaml': set(),
    'diagrams/scenario': {'diagrams/yaml'},
    'diagrams/experiment': {'diagrams/scenario'},
    'diagrams/run': {'diagrams/experiment', 'diagrams/scenario', 'diagrams/yaml'},
    'diagrams/sweep': {'diagrams/run', 'diagrams/scenario', 'diagrams/yaml'},
    'diagrams/animation': {'diagrams/run', 'diagrams/scenario', 'diagrams/yaml'},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def unit(path):
    parts = path.split('/')
    if parts[0] in ('plant', 'blocks', 'diagrams'):
        return '/'.join(parts[:2]) if len(parts) > 2 else parts[0]
    return parts[0]


def sources():
    for layer in LAYERS:
        for directory, _, files in os.walk(os.path.join(ROOT, layer)):
            for name in sorted(files):
                if name.endswith(('.h', '.cc')):
                    yield os.path.relpath(os.path.join(directory, name), ROOT)


def includes(path):
    with open(os.path.join(ROOT, path), encoding='utf-8') as text:
        for number, line in enumerate(text, 1):
            match = INCLUDE.match(line)
            if match and os.path.exists(os.path.join(ROOT, match.group(1))):
                yield number, match.group(1)


def layering_problems(graph):
    for path, edges in graph.items():
        a = unit(path)
        for number, target in edges:
            b = unit(target)
            if a == b:
                continue
            la, lb = LAYERS.index(a.split('/')[0]), LAYERS.index(b.split('/')[0])
            if lb > la:
                yield f'{path}:{number}: includes {target}, a layer above ({b} over {a})'
            elif lb == la and b not in ALLOWED.get(a, set()):
                yield f'{path}:{number}: includes {target}: {a} may not include its sibling {b}'


def cycle_problems(graph):
    state = {}
    for start in graph:
        if start in state:
            continue
        stack = [(start, iter(graph.get(start, ())))]
        trail = [start]
        state[start] = 'open'
        while stack:
            node, edges = stack[-1]
            step = next(edges, None)
            if step is None:
                state[node] = 'done'
                stack.pop()
                trail.pop()
                continue
            target = step[1]
            if state.get(target) == 'open':
                yield 'include cycle: ' + ' -> '.join(trail[trail.index(target):] + [target])
            elif target not in state and target in graph:
                state[target] = 'open'
                stack.append((target, iter(graph[target])))
                trail.append(target)


def main():
    graph = {path: list(includes(path)) for path in sources()}
    problems = list(layering_problems(graph)) + list(cycle_problems(graph))
    for problem in problems:
        print(problem)
    print(f'{len(problems)} include problems' if problems else
          f'{len(graph)} files: layers kept, no include cycle')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
