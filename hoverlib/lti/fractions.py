"""Partial fractions of a rational transfer function, Appendix D sections 1.3-1.6.

The inverse Laplace transform of the thesis (Eq D.13) expands ``Y(s) = P(s)/Q(s)``
over the roots of ``Q``: distinct real roots (Eqs D.14-D.17), a repeated real
root (Eqs D.18-D.21) and complex pairs (Eqs D.22-D.27). Appendix D leaves out
repeated complex pairs. This module covers all of them, and the case in between
that floating point forces on any program starting from expanded coefficients:
roots that are *nearly* repeated.

Clusters
--------
Root finding splits a root of multiplicity ``m`` by about ``eps**(1/m)`` relative
(2e-3 for a sixfold root), and a lightly separated pair (a complex pair close to
the real axis, two close real poles) has residues of size one over the
separation that cancel in the response. Treating such roots as distinct loses
digits; merging them into one repeated root changes the model. Neither is done
here. Poles within :data:`~hoverlib.lti.CLUSTER_TOL` of each other (relative, single linkage)
form one **block**: the factor ``q(w) = prod(w - d_i)`` of their deviations
``d_i`` from the block's centre ``c`` (``w = s - c``) is kept exactly, and the
block's share of ``Y(s)`` is

.. math::

    \\frac{P_c(s - c)}{q(s - c)}, \\qquad P_c \\equiv N \\, R^{-1} \\pmod q ,

with ``N`` the numerator and ``R`` the product of the other pole factors. ``P_c``
is computed by evaluating ``N/R`` at the companion matrix of ``q`` (polynomial
arithmetic modulo ``q``), never from expanded polynomials. For an exactly
repeated root ``q = w^m`` and the coefficients of ``P_c`` are the ``A_{qj}`` of
Eq D.19; a block of one pole is Eq D.16. The block's time function
``e^{ct} h(t)``, ``h(t) = e_{m-1}^T e^{W t} p`` (``W`` the companion matrix), is
computed by a matrix exponential, so nothing is divided by a small separation.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg

from hoverlib.lti.factors import REAL_RTOL

__all__ = ["CLUSTER_TOL", "Block", "PartialFractions", "clusters", "partial_fractions_zpk", "expm_apply"]

#: Poles closer than this, relative to the larger magnitude (magnitudes floored at 1e-8 of
#: the largest pole), belong to one block (single linkage). Inside a block nothing is
#: divided by a separation, so the value trades only conditioning: distinct poles at this
#: separation lose about ``eps / CLUSTER_TOL**(m-1)`` for ``m`` such poles.
CLUSTER_TOL = 2e-2


def clusters(p: np.ndarray) -> list[tuple[complex, np.ndarray, bool]]:
    """Group the poles ``p`` (a conjugate-symmetric set) into blocks.

    Returns
    -------
    list of (centre, members, pair)
        ``members`` are the poles of the block; ``pair`` is True for a block in the upper
        half-plane, which stands for itself and its conjugate block; a block symmetric
        about the real axis has a real ``centre``. Blocks in the lower half-plane are left
        out. Real blocks come first, then pairs, each in the order of ``p``.
    """
    p = np.asarray(p, dtype=complex).ravel()
    if p.size == 0:
        return []
    mag = np.abs(p)
    mag = np.maximum(mag, 1e-8 * mag.max()) if mag.max() > 0 else np.ones(p.size)
    lim = CLUSTER_TOL * np.maximum(mag[:, None], mag[None, :])
    close = np.abs(p[:, None] - p[None, :]) <= lim
    n = p.size
    if np.count_nonzero(close) == n:  # only the diagonal: every pole its own block
        groups = [[i] for i in range(n)]
    else:
        label = list(range(n))

        def find(i: int) -> int:
            while label[i] != i:
                label[i] = label[label[i]]
                i = label[i]
            return i

        for i, j in zip(*np.nonzero(np.triu(close, 1)), strict=True):
            ri, rj = find(int(i)), find(int(j))
            if ri != rj:
                label[max(ri, rj)] = min(ri, rj)
        roots: dict[int, list[int]] = {}
        for i in range(n):
            roots.setdefault(find(i), []).append(i)
        groups = list(roots.values())
    real_blocks, pair_blocks = [], []
    for g in groups:
        members = p[g]
        im = members.imag
        tiny = REAL_RTOL * mag[g]
        if np.all(im > tiny):
            c = complex(np.mean(members)) if len(g) > 1 else complex(members[0])
            pair_blocks.append((c, members, True))
        elif np.all(im < -tiny):
            continue
        else:
            c = float(np.mean(members.real)) if len(g) > 1 else float(members[0].real)
            real_blocks.append((complex(c, 0.0), members, False))
    return real_blocks + pair_blocks


@dataclass(frozen=True)
class Block:
    """One block of a partial-fraction expansion: ``P(w)/q(w)`` with ``w = s - centre``.

    In the scaled variable ``omega = w / scale`` the block is the state-space model
    ``x' = (centre I + scale W) x + p u``, ``y = scale**(1-m) x[m-1]`` (``W`` the companion
    matrix of ``q(scale omega) / scale**m``).

    Attributes
    ----------
    centre : complex
        ``c``: the pole (a simple block) or the mean of the block's poles.
    local : numpy.ndarray
        Coefficients ``a_0 .. a_{m-1}`` (ascending) of the monic
        ``q(scale omega)/scale**m = omega^m + a_{m-1} omega^{m-1} + ... + a_0``; all zero for
        an exactly repeated pole (Eq D.18) or a simple one.
    numerator : numpy.ndarray
        ``p_0 .. p_{m-1}``: ``P(w) = sum_k p_k (w / scale)^k``.
    scale : float
        The scale of ``omega``.
    pair : bool
        The block stands for itself and its complex conjugate (its terms count twice, real part).
    """

    centre: complex
    local: np.ndarray
    numerator: np.ndarray
    scale: float
    pair: bool

    @property
    def multiplicity(self) -> int:
        """Number of poles in the block (``gamma`` of Eq D.18 for a repeated pole)."""
        return int(self.numerator.size)

    @property
    def repeated(self) -> bool:
        """True when ``q = w^m`` to rounding: an exactly repeated pole (Eq D.18)."""
        return bool(np.all(np.abs(self.local) <= 64 * np.finfo(float).eps))

    def companion(self) -> np.ndarray:
        """``W``: multiplication by ``omega`` modulo the block's local polynomial, power basis."""
        m = self.multiplicity
        W = np.zeros((m, m), dtype=complex if self.pair or np.iscomplexobj(self.local) else float)
        W[np.arange(1, m), np.arange(m - 1)] = 1.0
        W[:, m - 1] -= self.local
        return W

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(A, B, C)`` of the block (complex for a pair): ``C (sI - A)^{-1} B = P(s-c)/q(s-c)``."""
        m = self.multiplicity
        A = self.centre * np.eye(m) + self.scale * self.companion()
        if not self.pair:
            A = A.real
        C = np.zeros(m)
        C[m - 1] = self.scale ** (1 - m)
        return A, self.numerator.copy(), C

    def coefficients(self) -> np.ndarray:
        """Coefficients ``A_j`` of ``1/(s - c)^j``, ``j = 1..m`` (Eq D.19); only for a repeated block."""
        if not self.repeated:
            raise ValueError("a cluster of distinct poles has no Jordan coefficients; use its local polynomial")
        m = self.multiplicity
        return np.array([self.numerator[m - j] / self.scale ** (m - j) for j in range(1, m + 1)])

    def __call__(self, t: np.ndarray) -> np.ndarray:
        """The block's time function ``e^{ct} h(t)`` (complex for a pair, before doubling)."""
        with np.errstate(over="ignore", invalid="ignore"):
            e = np.exp(self.centre * t) if self.pair else np.exp(self.centre.real * t)
            m = self.multiplicity
            if m == 1:
                return self.numerator[0] * e
            if self.repeated:  # Eq D.21: sum_j A_j t^(j-1)/(j-1)!
                a = self.coefficients()
                poly = np.full(t.shape, a[m - 1] / math.factorial(m - 1), dtype=complex)
                for j in range(m - 2, -1, -1):
                    poly = poly * t + a[j] / math.factorial(j)
                return poly * e
            v = expm_apply(self.scale * self.companion(), self.numerator.astype(complex), t)
            return self.scale ** (1 - m) * v[m - 1] * e


def expm_apply(M: np.ndarray, v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``expm(M t_i) v`` for every ``t_i >= 0`` (columns of the result).

    Anchors ``expm(M j tau) v`` at spacing ``tau = 1/||M||`` by repeated multiplication,
    then a Taylor series over the remaining ``t - j tau < tau`` (about 18 terms to
    rounding), so no term of a series exceeds its sum by more than ``e``.
    """
    t = np.asarray(t, dtype=float)
    m = v.size
    norm = float(np.linalg.norm(M, 1))
    tmax = float(t.max()) if t.size else 0.0
    tau = 1.0 / norm if norm * tmax > 1.0 else max(tmax, 1e-300)
    idx = np.floor(t / tau).astype(int)
    idx = np.minimum(idx, int(np.floor(tmax / tau)))
    n_anchor = int(idx.max()) + 1 if t.size else 1
    E = scipy.linalg.expm(M * tau)
    anchors = np.empty((m, n_anchor), dtype=complex)
    anchors[:, 0] = v
    for j in range(1, n_anchor):
        anchors[:, j] = E @ anchors[:, j - 1]
    dt = t - idx * tau
    term = anchors[:, idx]
    out = term.copy()
    for k in range(1, 40):
        term = (M @ term) * (dt / k)
        out += term
        if np.max(np.abs(term)) <= 1e-18 * max(np.max(np.abs(out)), 1e-300):
            break
    return out


@dataclass(frozen=True)
class PartialFractions:
    """``Y(s) = direct + sum over blocks of P(s - c)/q(s - c)`` (Eqs D.15-D.24, see
    :class:`~hoverlib.lti.fractions.Block`).

    Only one block of each complex-conjugate pair is stored (the one in the upper
    half-plane); its conjugate's terms are the complex conjugates.

    Attributes
    ----------
    blocks : tuple of Block
    direct : float
        The constant ``d'`` of Eq D.1 (a Dirac impulse ``d' delta(t)`` in the time domain).
    """

    blocks: tuple[Block, ...]
    direct: float

    def __iter__(self) -> Iterator[Block]:
        return iter(self.blocks)

    @property
    def poles(self) -> np.ndarray:
        """The centre of each block (a pole, or the mean of a cluster's poles)."""
        return np.array([b.centre for b in self.blocks], dtype=complex)

    @property
    def multiplicity(self) -> np.ndarray:
        """Poles per block (``gamma`` of Eq D.18 for a repeated pole)."""
        return np.array([b.multiplicity for b in self.blocks], int)

    @property
    def pair(self) -> np.ndarray:
        """Whether each block stands for a complex-conjugate pair of blocks."""
        return np.array([b.pair for b in self.blocks], bool)

    def __call__(self, t: object) -> np.ndarray:
        """The inverse Laplace transform at times ``t >= 0`` (without ``d' delta(t)``).

        Distinct real poles: Eq D.17, ``A e^{s t}``. Repeated poles: Eq D.21. A complex
        pair ``-a +/- j w``: the sum of Eqs D.25 and D.27, ``e^{-at} (A_1 cos w t + A sin w t)``
        with ``A_1 = 2 Re A``, ``A = -2 Im A`` for the residue ``A`` at ``-a + j w``. A
        cluster: its block's matrix exponential.
        """
        t = np.asarray(t, dtype=float)
        y = np.zeros(t.shape)
        grid = _uniform_grid(t)
        with np.errstate(over="ignore", invalid="ignore"):
            for b in self.blocks:
                if b.multiplicity == 1:
                    e = _exp_t(b.centre if b.pair else b.centre.real, t, grid)
                    r = b.numerator[0]
                    y += 2.0 * (r * e).real if b.pair else r.real * e
                else:
                    v = b(t)
                    y += 2.0 * v.real if b.pair else v.real
        return y

    def cosine_terms_only(self) -> PartialFractions:
        """The expansion with the sine part of every simple complex pair dropped: Eq D.25 as the thesis writes it."""
        blocks = tuple(
            replace(b, numerator=b.numerator.real + 0j) if (b.pair and b.multiplicity == 1) else b
            for b in self.blocks
        )
        return replace(self, blocks=blocks)

    def table(self) -> list[dict[str, object]]:
        """One row per block, named by the case of Appendix D that covers it."""
        rows: list[dict[str, object]] = []
        for b in self.blocks:
            m = b.multiplicity
            if not b.pair:
                if m == 1:
                    rows.append({"case": "distinct real (D.17)", "pole": b.centre.real,
                                 "coefficients": [b.numerator[0].real]})  # fmt: skip
                elif b.repeated:
                    rows.append({"case": f"repeated real, gamma={m} (D.21)", "pole": b.centre.real,
                                 "coefficients": b.coefficients().real.tolist()})  # fmt: skip
                else:
                    rows.append({"case": f"cluster of {m} poles about a real centre (block)",
                                 "pole": b.centre.real, "coefficients": b.numerator.real.tolist()})  # fmt: skip
            else:
                coef = b.coefficients() if (m == 1 or b.repeated) else b.numerator
                if m == 1:
                    case = "complex pair (D.25 + D.27)"
                elif b.repeated:
                    case = f"repeated complex pair, gamma={m} (beyond App. D)"
                else:
                    case = f"cluster of {m} complex poles (block, beyond App. D)"
                rows.append({"case": case, "pole": b.centre,
                             "cos coefficient A_1": (2 * coef.real).tolist(),
                             "sin coefficient A": (-2 * coef.imag).tolist()})  # fmt: skip
        return rows


_BLOCK = 64


def _uniform_grid(t: np.ndarray) -> tuple[float, float] | None:
    """``(t0, dt)`` if ``t`` is ``t0 + k dt`` to a few ulps (linspace, arange), else None."""
    n = t.size
    if n < 4 * _BLOCK:
        return None
    t0, dt = float(t[0]), (float(t[-1]) - float(t[0])) / (n - 1)
    dev = np.max(np.abs(t - (t0 + dt * np.arange(n))))
    return (t0, dt) if dev <= 8 * np.finfo(float).eps * max(abs(t[-1]), abs(t0)) else None


def _exp_t(p: complex | float, t: np.ndarray, grid: tuple[float, float] | None) -> np.ndarray:
    """``exp(p t)``; on a uniform grid as exp(p t_block) * exp(p j dt), to about 2 ulps."""
    if grid is None:
        return np.exp(p * t)
    t0, dt = grid
    n = t.size
    nb = -(-n // _BLOCK)
    outer = np.exp(p * (t0 + dt * _BLOCK * np.arange(nb)))
    inner = np.exp(p * (dt * np.arange(_BLOCK)))
    return (outer[:, None] * inner[None, :]).ravel()[:n]


def _block(c: complex, members: np.ndarray, pair: bool, z: np.ndarray, k: float, others: np.ndarray) -> Block:
    """The block of the poles ``members`` about ``c``; ``others`` are every other pole of the model."""
    d = members - c
    m = members.size
    scale = max(abs(c), float(np.max(np.abs(d))))
    if scale == 0:
        scale = max(float(np.max(np.abs(others))) if others.size else 1.0, 1e-300)
    q = np.poly(d / scale)[::-1][:m]  # ascending a_0 .. a_{m-1} of the monic local polynomial
    if not pair:
        q = q.real
    blk = Block(complex(c), q, np.zeros(m, complex), float(scale), pair)
    W = scale * blk.companion()
    eye = np.eye(m)
    v = np.zeros(m, complex)
    v[0] = k
    for zi in z:  # N(c I + W) e_0
        v = ((c - zi) * eye + W) @ v
    for pj in others:  # R(c I + W)^{-1}
        v = np.linalg.solve((c - pj) * eye + W, v)
    return replace(blk, numerator=v)


def partial_fractions_zpk(z: np.ndarray, p: np.ndarray, k: float) -> PartialFractions:
    """Partial fractions of ``k prod(s - z) / prod(s - p)`` (Eqs D.14-D.24), inputs already checked.

    Simple poles: residues by Eq D.16 from the factors. Clusters (:func:`~hoverlib.lti.fractions.clusters`): blocks
    (see the module docstring). Nothing is formed from expanded polynomials.
    """
    direct = float(k) if (z.size == p.size and k != 0) else 0.0
    groups = clusters(p)
    if all(g[1].size == 1 for g in groups):
        c = np.array([g[0] for g in groups], dtype=complex)
        pair = np.array([g[2] for g in groups], bool)
        full = np.concatenate([c, np.conj(c[pair])])
        diff = c[:, None] - full[None, :]
        diff[np.arange(c.size), np.arange(c.size)] = 1.0
        res = k * np.prod(c[:, None] - z[None, :], axis=1) / np.prod(diff, axis=1)
        zero = np.zeros(1)
        blocks = tuple(Block(ci, zero, np.array([ri]), max(abs(ci), 1e-300), bool(pi))
                       for ci, ri, pi in zip(c.tolist(), res.tolist(), pair.tolist(), strict=True))  # fmt: skip
        return PartialFractions(blocks, direct)
    blocks = []
    for c, members, pair in groups:
        blocks.append(_block(c, members, pair, z, k, _others(p, members)))
    return PartialFractions(tuple(blocks), direct)


def _others(p: np.ndarray, mine: np.ndarray) -> np.ndarray:
    """``p`` without one occurrence of each entry of ``mine``."""
    rest = list(p.tolist())
    for v in mine.tolist():
        i = min(range(len(rest)), key=lambda j: abs(rest[j] - v))
        rest.pop(i)
    return np.array(rest, dtype=complex)
