"""Sparse Jacobians by finite differences with column colouring over the body-element graph.

Nodes are the free bodies (6 columns each, plus the modal coordinates of a flexible body) and
the element states (1 column each); the states of one element are neighbours of each other (a
motor's current depends on its controller's integrator). Two nodes
may be perturbed together when no residual row sees both, i.e. when they are more than two
edges apart (distance-2 colouring, Curtis-Powell-Reid), so a chain needs 3 colours whatever its
length.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from modelkit.mbs.assembly import Assembly


@dataclass
class Graph:
    """Columns and closed neighbourhoods of the nodes, and their colours: of all nodes, of the
    nodes other than flexible bodies (`rigid_colours`, for a refresh that keeps the columns of the
    modal coordinates), and of the rigid bodies that carry gear meshes or rolling bearings
    (`varying_colours`: their columns change within a revolution)."""

    columns: list[np.ndarray]
    neighbourhood: list[list[int]]
    colours: list[list[int]]
    rigid_colours: list[list[int]]
    varying_colours: list[list[int]]
    n: int
    rows: list[np.ndarray] = field(init=False)  # rows that see the columns of each node, ascending
    indptr: np.ndarray = field(init=False)  # the Jacobian's CSC pattern: column c has the rows of its node
    indices: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.rows = [np.sort(np.concatenate([self.columns[r] for r in hood])) for hood in self.neighbourhood]
        node_of = np.zeros(self.n, dtype=np.int64)
        for v, cols in enumerate(self.columns):
            node_of[cols] = v
        counts = np.array([self.rows[v].size for v in node_of], dtype=np.int64)
        self.indptr = np.concatenate([[0], np.cumsum(counts)])
        self.indices = np.concatenate([self.rows[v] for v in node_of]) if self.n else np.zeros(0, dtype=np.int64)


# element families whose stiffness changes within a revolution of their shafts: the mesh
# stiffness with the tooth contacts, the rolling elements' load zone with the cage angle
VARYING_FAMILIES = ("gear_mesh", "ball_bearing", "roller_bearing")


def _colour(nodes: list[int], adjacency: list[set[int]]) -> list[list[int]]:
    """Greedy distance-2 colouring of `nodes` (two of them share a colour only when no residual
    row sees both: neither adjacent nor with a common neighbour, among all nodes)."""
    colour: dict[int, int] = {}
    for v in nodes:
        forbidden = {colour.get(x, -1) for x in adjacency[v]}
        for x in adjacency[v]:
            forbidden |= {colour.get(y, -1) for y in adjacency[x]}
        c = 0
        while c in forbidden:
            c += 1
        colour[v] = c
    groups: list[list[int]] = [[] for _ in range(max(colour.values(), default=-1) + 1)]
    for v in nodes:
        groups[colour[v]].append(v)
    return groups


def build_graph(assembly: Assembly) -> Graph:
    nb_, nz = assembly.n_bodies, assembly.n_states
    adjacency: list[set[int]] = [set(s) for s in assembly.neighbours] + [set() for _ in range(nz)]
    for k, bodies in enumerate(assembly.state_bodies):
        node = nb_ + k
        for b in bodies:
            adjacency[node].add(b)
            adjacency[b].add(node)
            for other in bodies:
                if other != b:
                    adjacency[b].add(other)
    siblings: dict[int, list[int]] = {}
    for k, e in enumerate(assembly.state_elements):
        siblings.setdefault(e, []).append(nb_ + k)
    for nodes in siblings.values():
        for v in nodes:
            adjacency[v].update(x for x in nodes if x != v)
    first_state = 6 * nb_ + assembly.n_modal
    columns = assembly.node_columns() + [np.array([first_state + k]) for k in range(nz)]
    neighbourhood = [sorted({v, *adjacency[v]}) for v in range(nb_ + nz)]
    flexible = {int(b) for b in assembly.flexible.body}
    rigid = [v for v in range(nb_ + nz) if v not in flexible]
    varying = sorted({b for family, ends in zip(assembly.element_families, assembly.element_bodies)
                      if family in VARYING_FAMILIES for b in ends if 0 <= b < nb_ and b not in flexible})
    return Graph(columns, neighbourhood, _colour(list(range(nb_ + nz)), adjacency), _colour(rigid, adjacency),
                 _colour(varying, adjacency), first_state + nz)


def finite_difference(graph: Graph, x: np.ndarray, f: Callable[[np.ndarray, np.ndarray], None],
                      relative_step: float = 1e-6, central: bool = False, minimum_step: float = 1.0,
                      previous: sp.csc_matrix | None = None, colours: list[list[int]] | None = None) -> sp.csc_matrix:
    """Jacobian of f (called as f(x, out)) at x: one evaluation per colour and column slot, two
    when `central` (error of order step^2 instead of step, for an iteration matrix that lets
    modified Newton converge in one iteration on linear problems). The step of column c is
    relative_step * max(minimum_step, |x_c|).

    The matrix has the graph's fixed pattern (every row a node's neighbourhood sees), so that its
    factorisation can reuse an ordering. With `previous` (an earlier result of this function for
    the same graph), only the columns of the nodes other than flexible bodies are differenced and
    the modal columns are taken from `previous`: a few dozen evaluations instead of one per modal
    coordinate; with `colours` too (e.g. `graph.varying_colours`), only the columns of their nodes."""
    n = graph.n
    if colours is None:
        colours = graph.colours if previous is None else graph.rigid_colours
    f0 = np.zeros(n)
    f(x, f0)
    fp = np.zeros(n)
    fm = np.zeros(n)
    data = np.zeros(graph.indices.size) if previous is None else previous.data.copy()
    xp = x.copy()
    for group in colours:
        width = max(len(graph.columns[v]) for v in group)
        for slot in range(width):
            xp[:] = x
            perturbed = []
            for v in group:
                if slot < len(graph.columns[v]):
                    col = graph.columns[v][slot]
                    step = relative_step * max(minimum_step, abs(x[col]))
                    xp[col] += step
                    perturbed.append((v, col, step))
            f(xp, fp)
            if central:
                for _, col, step in perturbed:
                    xp[col] -= 2.0 * step
                f(xp, fm)
            for v, col, step in perturbed:
                r = graph.rows[v]
                data[graph.indptr[col]:graph.indptr[col + 1]] = (fp[r] - fm[r]) / (2.0 * step) if central \
                    else (fp[r] - f0[r]) / step
    return sp.csc_matrix((data, graph.indices, graph.indptr), shape=(n, n))
