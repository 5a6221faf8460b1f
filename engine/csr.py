"""The sparse matrices of a time-layered MDP: scipy's CSR for large models, a numpy-only one
for small models.

Importing scipy.sparse costs about 0.15 s (it loads much of numpy with it), more than the
whole build and solve of a model of a few hundred states. So a model whose sweep is little
work keeps its matrices in `SmallCsr`: the same three arrays (data, indices, indptr) and the
few operations the build, the count and the sweep use, each computed as scipy computes it
(every row's products summed in stored order, starting from zero), so the values are the
same to the last bit. Larger models use `scipy.sparse.csr_matrix`, as before; code that
needs more of scipy's interface converts with `as_scipy`. A large reachable model's outcomes
are a `CodedCsr`: a code per entry into a table of the few distinct probabilities, decoded
by the sweep a piece of rows at a time (`entry_values`, `values_at`).

>>> m = from_coo(np.array([0.5, 0.25, 0.25]), np.array([0, 0, 1]), np.array([1, 1, 0]),
...              (2, 2))
>>> m.indptr.tolist(), m.indices.tolist(), m.data.tolist()
([0, 1, 2], [1, 0], [0.75, 0.25])
>>> (m @ np.array([2.0, 4.0])).tolist(), (m.T @ np.array([1.0, 1.0])).tolist()
([3.0, 0.5], [0.25, 0.75])
"""
from __future__ import annotations

from typing import TYPE_CHECKING, TypeAlias

import numpy as np

if TYPE_CHECKING:
    import scipy.sparse as sp

Matrix: TypeAlias = "SmallCsr | CodedCsr | sp.csr_matrix"

__all__ = ["SMALL_WORK", "CodedCsr", "CodedVector", "SmallCsr", "as_scipy", "coded",
           "entry_values", "first_rows", "from_arrays", "from_coo", "is_small", "ranges",
           "transposed_product", "values_at", "with_arrays"]

# A model's matrices are small when its outcome entries times its layers stay below this:
# the numpy product costs about 10 ns more per entry than scipy's (measured at 3,000-300,000
# entries), so a sweep of a small model pays at most about 10 ms for not importing scipy.
SMALL_WORK = 2**20
SMALL_ENTRIES = 2**16  # a matrix made before the horizon is known (the difficulty draws)


def _selected(indptr: np.ndarray, rows, kind: str) -> tuple[np.ndarray, np.ndarray]:
    """The row pointer of the rows `rows` (an integer array) in that order, and the entries
    they take from a matrix with row pointer `indptr`."""
    rows = np.asarray(rows)
    if rows.ndim != 1 or rows.dtype.kind not in "iu":
        raise TypeError(f"{kind} selects rows by an integer array only")
    counts = np.diff(indptr)[rows]
    selected = np.zeros(len(rows) + 1, indptr.dtype)
    np.cumsum(counts, out=selected[1:])
    return selected, ranges(indptr[rows], counts)


class SmallCsr:
    """A CSR matrix in numpy arrays alone: shape, data, indices, indptr as in scipy, with
    products by a vector (`m @ x`, `m.T @ x`), row selection (`m[rows]`, an integer array)
    and `sum_duplicates`."""

    __slots__ = ("data", "indices", "indptr", "shape", "_rows")

    def __init__(self, data: np.ndarray, indices: np.ndarray, indptr: np.ndarray,
                 shape: tuple[int, int], rows: np.ndarray | None = None):
        self.data, self.indices, self.indptr = data, indices, indptr
        self.shape = (int(shape[0]), int(shape[1]))
        self._rows = rows  # the row of each entry, made on first use

    @property
    def nnz(self) -> int:
        return int(self.indptr[-1])

    @property
    def T(self) -> _Transposed:  # (scipy's name)
        return _Transposed(self)

    def entry_rows(self) -> np.ndarray:
        """The row of each stored entry."""
        if self._rows is None:
            self._rows = np.repeat(np.arange(self.shape[0], dtype=np.intp),
                                   np.diff(self.indptr))
        return self._rows

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        # bincount adds each row's products in entry order, as scipy's csr_matvec does.
        return np.bincount(self.entry_rows(), weights=self.data * x[self.indices],
                           minlength=self.shape[0])

    def __getitem__(self, rows: np.ndarray) -> SmallCsr:
        """The rows `rows` (an integer array), in that order."""
        indptr, at = _selected(self.indptr, rows, "SmallCsr")
        return SmallCsr(self.data[at], self.indices[at], indptr, (len(indptr) - 1, self.shape[1]))

    def first_rows(self, rows: int) -> SmallCsr:
        """The first `rows` rows, sharing the arrays."""
        end = self.indptr[rows]
        return SmallCsr(self.data[:end], self.indices[:end], self.indptr[:rows + 1],
                        (rows, self.shape[1]), self.entry_rows()[:end])

    def sum_duplicates(self) -> None:
        """Sort each row by column and add up the entries of a repeated column (in place)."""
        self.data, self.indices, self.indptr, self._rows = _canonical(
            self.data, self.entry_rows(), self.indices, self.shape, self.indices.dtype)

    def tocsr(self) -> SmallCsr:
        """As scipy's for a CSR matrix: the matrix itself."""
        return self


class _Transposed:
    """`m.T` for a product `m.T @ x` (scipy's CSC product: entry order again)."""

    def __init__(self, matrix: SmallCsr):
        self.matrix = matrix

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        m = self.matrix
        return np.bincount(m.indices, weights=m.data * x[m.entry_rows()], minlength=m.shape[1])


class CodedCsr:
    """A large CSR matrix whose values are few (a model's outcome probabilities: a handful
    of distributions), stored as a table of the distinct values and a code per entry (one,
    two or four bytes instead of eight). `values(low, high)` and `values_at(positions)` decode
    the entries a reader needs, the float64 values themselves (the table holds their bits);
    `data` decodes them all, and products and row selections go through scipy's matrix on
    the decoded values, for the readers that need the whole.

    >>> m = coded(from_coo(np.array([0.5, 0.25, 0.25]), np.array([0, 1, 1]),
    ...                    np.array([1, 0, 1]), (2, 2), small=False))
    >>> m.table.tolist(), m.codes.tolist(), m.values(1, 3).tolist()
    ([0.25, 0.5], [1, 0, 0], [0.25, 0.25])
    >>> (m @ np.array([2.0, 4.0])).tolist(), m[np.array([1])].toarray().tolist()
    ([2.0, 1.5], [[0.25, 0.25]])
    """

    __slots__ = ("codes", "table", "indices", "indptr", "shape")

    def __init__(self, codes: np.ndarray, table: np.ndarray, indices: np.ndarray,
                 indptr: np.ndarray, shape: tuple[int, int]):
        self.codes, self.table, self.indices, self.indptr = codes, table, indices, indptr
        self.shape = (int(shape[0]), int(shape[1]))

    @property
    def nnz(self) -> int:
        return int(self.indptr[-1])

    @property
    def dtype(self) -> np.dtype:
        return self.table.dtype

    @property
    def data(self) -> np.ndarray:
        """Every entry's value (a new array: the readers of a few entries take `values`)."""
        return self.table[self.codes]

    def values(self, low: int, high: int) -> np.ndarray:
        """The values of entries low..high-1."""
        return self.table[self.codes[low:high]]

    def values_at(self, positions: np.ndarray) -> np.ndarray:
        return self.table[self.codes[positions]]

    def first_rows(self, rows: int) -> CodedCsr:
        """The first `rows` rows, sharing the arrays."""
        end = int(self.indptr[rows])
        return CodedCsr(self.codes[:end], self.table, self.indices[:end],
                        self.indptr[:rows + 1], (rows, self.shape[1]))

    def decoded(self):
        """scipy's matrix on the decoded values (the same indices and row pointer)."""
        return from_arrays(self.data, self.indices, self.indptr, self.shape, small=False)

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        return self.decoded() @ x

    @property
    def T(self):  # (scipy's name)
        return self.decoded().T

    def __getitem__(self, rows: np.ndarray):
        """The rows `rows` (an integer array), in that order, as scipy's matrix."""
        indptr, at = _selected(self.indptr, rows, "CodedCsr")
        return from_arrays(self.values_at(at), self.indices[at], indptr,
                           (len(indptr) - 1, self.shape[1]), small=False)

    def tocsr(self):
        return self.decoded()


class CodedVector(np.lib.mixins.NDArrayOperatorsMixin):
    """A long float64 vector of few distinct values (a large reachable model's rewards per
    choice: four on a ring of shelves), as a table of them and a code per element (one,
    two or four bytes instead of eight). Indexing decodes what it selects; numpy reads it
    as the decoded array (`np.asarray`, arithmetic and comparisons give plain arrays), so
    a reader of the whole sees the same float64 values to the last bit.

    >>> v = CodedVector(np.array([1, 0, 1], np.uint8), np.array([0.0, 2.5]))
    >>> v[np.array([0, 2])].tolist(), (v * 2).tolist(), v.nonzero_positions().tolist()
    ([2.5, 2.5], [5.0, 0.0, 5.0], [0, 2])
    """

    __slots__ = ("codes", "table")
    _READERS = frozenset({"astype", "copy", "tolist", "sum", "max", "min", "any", "all",
                          "mean", "reshape", "ravel", "view", "tobytes"})

    def __init__(self, codes: np.ndarray, table: np.ndarray):
        self.codes, self.table = codes, table

    @property
    def shape(self) -> tuple[int, ...]:
        return self.codes.shape

    @property
    def dtype(self) -> np.dtype:
        return self.table.dtype

    @property
    def ndim(self) -> int:
        return 1

    @property
    def size(self) -> int:
        return int(self.codes.size)

    @property
    def nbytes(self) -> int:
        return int(self.codes.nbytes + self.table.nbytes)

    def __len__(self) -> int:
        return len(self.codes)

    def __getitem__(self, key):
        return self.table[self.codes[key]]

    def __iter__(self):
        return iter(np.asarray(self))

    def __array__(self, dtype=None, copy=None) -> np.ndarray:
        values = self.table[self.codes]
        return values if dtype is None else values.astype(dtype, copy=False)

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        if any(isinstance(x, CodedVector) for x in kwargs.get("out", ())):
            return NotImplemented  # (written into: never, it is read only)
        inputs = tuple(np.asarray(x) if isinstance(x, CodedVector) else x for x in inputs)
        return getattr(ufunc, method)(*inputs, **kwargs)

    def __getattr__(self, name: str):
        """An array method that reads the values (`_READERS`), on the decoded array."""
        if name in CodedVector._READERS:
            return getattr(np.asarray(self), name)
        raise AttributeError(name)

    def nonzero_positions(self) -> np.ndarray:
        """The positions of the elements other than 0 (`np.flatnonzero` of the values, by
        their codes: no decoded copy of all)."""
        return np.flatnonzero((self.table != 0)[self.codes])


# The entries a matrix is coded a piece at a time (its sorts and searches stay small).
CODE_CHUNK = 1 << 20


def distinct(ordered: np.ndarray) -> np.ndarray:
    """The distinct values of a non-decreasing array (np.unique would sort it again, and
    its first call imports numpy.ma, a cost a small check notices)."""
    if len(ordered) < 2:
        return ordered
    return ordered[np.concatenate([[True], ordered[1:] != ordered[:-1]])]


def coded(matrix: Matrix) -> Matrix:
    """The matrix as a `CodedCsr` (a small or coded one: itself), its codes of one, two or
    (past 65,536 distinct values, by their bits) four bytes. The codes are found a piece of
    entries at a time, so the coding adds no more than the codes to the matrix's arrays."""
    if isinstance(matrix, (SmallCsr, CodedCsr)) or matrix.data.dtype != np.float64:
        return matrix
    bits = matrix.data.view(np.uint64)
    table = np.zeros(0, np.uint64)
    for start in range(0, len(bits), CODE_CHUNK):
        chunk = distinct(np.sort(bits[start:start + CODE_CHUNK]))
        table = distinct(np.sort(np.concatenate([table, chunk])))
    code_type = (np.uint8 if len(table) <= 2**8 else np.uint16 if len(table) <= 2**16
                 else np.uint32)
    codes = np.empty(len(bits), code_type)
    for start in range(0, len(bits), CODE_CHUNK):
        part = bits[start:start + CODE_CHUNK]
        codes[start:start + len(part)] = np.searchsorted(table, part)
    return CodedCsr(codes, table.view(np.float64), matrix.indices, matrix.indptr,
                    matrix.shape)


def entry_values(matrix: Matrix, low: int, high: int) -> np.ndarray:
    """The values of the matrix's entries low..high-1 (decoded where it is coded)."""
    if isinstance(matrix, CodedCsr):
        return matrix.values(low, high)
    return matrix.data[low:high]


def values_at(matrix: Matrix, positions: np.ndarray) -> np.ndarray:
    """The values of the matrix's entries at `positions` (decoded where it is coded)."""
    if isinstance(matrix, CodedCsr):
        return matrix.values_at(positions)
    return matrix.data[positions]


def ranges(starts: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """The positions starts[i], starts[i] + 1, ..., starts[i] + counts[i] - 1, for every i
    in order (the entries of rows that start at `starts` and hold `counts` entries).

    >>> ranges(np.array([5, 0]), np.array([2, 3])).tolist()
    [5, 6, 0, 1, 2]
    """
    counts = np.asarray(counts)
    firsts = np.cumsum(counts) - counts
    return np.repeat(np.asarray(starts) - firsts, counts) + np.arange(int(counts.sum()))


def _index_type(size: int) -> type[np.signedinteger]:
    return np.int32 if size < 2**31 else np.int64


def _canonical(data, rows, cols, shape, index) -> tuple:
    """(data, indices, indptr, rows) sorted by (row, column), repeated positions summed in
    their given order (as scipy's per-row sort keeps them in rows of up to 16 entries)."""
    order = np.lexsort((cols, rows))  # stable
    rows, cols, data = rows[order], cols[order], data[order]
    if len(rows) > 1:
        new = np.empty(len(rows), bool)
        new[0] = True
        np.not_equal(rows[1:], rows[:-1], out=new[1:])
        new[1:] |= cols[1:] != cols[:-1]
        if not new.all():
            data = np.bincount(np.cumsum(new) - 1, weights=data).astype(data.dtype)
            rows, cols = rows[new], cols[new]
    indptr = np.zeros(shape[0] + 1, index)
    np.cumsum(np.bincount(rows, minlength=shape[0]), out=indptr[1:])
    return data, cols.astype(index, copy=False), indptr, rows.astype(np.intp, copy=False)


def from_coo(data, rows, cols, shape: tuple[int, int], small: bool | None = None) -> Matrix:
    """The CSR matrix with entries (rows[i], cols[i]) = data[i] (repeats summed), like
    `scipy.sparse.csr_matrix((data, (rows, cols)), shape=shape)`: a SmallCsr if `small`
    (None: if it has at most SMALL_ENTRIES entries), else scipy's."""
    data, rows, cols = np.asarray(data), np.asarray(rows), np.asarray(cols)
    if small is None:
        small = len(data) <= SMALL_ENTRIES
    if not small:
        import scipy.sparse as sp
        return sp.csr_matrix((data, (rows, cols)), shape=shape)
    data, indices, indptr, entry_rows = _canonical(data, rows.astype(np.intp), cols, shape,
                                                   _index_type(max(shape)))
    return SmallCsr(data, indices, indptr, shape, entry_rows)


def from_arrays(data, indices, indptr, shape: tuple[int, int], small: bool,
                rows: np.ndarray | None = None) -> SmallCsr | sp.csr_matrix:
    """The CSR matrix on the given arrays (shared, not copied): a SmallCsr if `small` (with
    the row of each entry, `rows`, where known), else scipy's."""
    if small:
        return SmallCsr(data, indices, indptr, shape, rows)
    return _scipy_on("csr", data, indices, indptr, shape)


def _scipy_on(kind: str, data, indices, indptr, shape: tuple[int, int]):
    """scipy's CSR (or CSC) matrix on the given arrays, never a copy of them. scipy's
    constructor copies an array that is a view of less than half of another (a row prefix,
    as most layers' are: ring_20 at 50 s, 12 MB at the solve's peak and the time to copy
    them in every such layer), so a matrix on arrays of one index type is made empty and
    given them (its other attributes are scipy's own)."""
    import scipy.sparse as sp
    make = sp.csr_matrix if kind == "csr" else sp.csc_matrix
    data, indices, indptr = np.asarray(data), np.asarray(indices), np.asarray(indptr)
    if indices.dtype != indptr.dtype or indptr.dtype.kind != "i" or data.dtype.byteorder == ">":
        return make((data, indices, indptr), shape=shape, copy=False)  # (scipy unifies them)
    matrix = make((data[:0], indices[:0], np.zeros(1, indptr.dtype)),
                  shape=(0, shape[1]) if kind == "csr" else (shape[0], 0))
    matrix.data, matrix.indices, matrix.indptr = data, indices, indptr
    matrix._shape = (int(shape[0]), int(shape[1]))
    return matrix


def with_arrays(like: Matrix, data, indices, indptr, shape: tuple[int, int]) -> Matrix:
    """A CSR matrix of the same kind as `like` on the given arrays (shared, not copied)."""
    if isinstance(like, SmallCsr):
        rows = like._rows if indptr is like.indptr else None
        return from_arrays(data, indices, indptr, shape, True, rows)
    return from_arrays(data, indices, indptr, shape, False)


def first_rows(matrix: Matrix, rows: int) -> Matrix:
    """The first `rows` rows of a CSR matrix, sharing its arrays (no copy)."""
    if rows == matrix.shape[0]:
        return matrix
    if isinstance(matrix, (SmallCsr, CodedCsr)):
        return matrix.first_rows(rows)
    end = matrix.indptr[rows]
    return with_arrays(matrix, matrix.data[:end], matrix.indices[:end],
                       matrix.indptr[:rows + 1], (rows, matrix.shape[1]))


def transposed_product(matrix: Matrix, x: np.ndarray, start: int = 0) -> np.ndarray:
    """`matrix[start:start + len(x)].T @ x`, on the matrix's arrays (scipy's transpose would
    copy a part's, see `_scipy_on`)."""
    stop = start + len(x)
    if isinstance(matrix, SmallCsr):
        part = matrix.first_rows(stop) if not start else matrix[np.arange(start, stop)]
        return part.T @ x
    low, high = int(matrix.indptr[start]), int(matrix.indptr[stop])
    indptr = matrix.indptr[:stop + 1] if not start else matrix.indptr[start:stop + 1] - low
    return _scipy_on("csc", entry_values(matrix, low, high), matrix.indices[low:high],
                     indptr, (matrix.shape[1], len(x))) @ x


def is_small(matrix: Matrix) -> bool:
    return isinstance(matrix, SmallCsr)


def as_scipy(matrix: Matrix) -> sp.csr_matrix:
    """The matrix as a scipy.sparse.csr_matrix (the same arrays, a coded one's values
    decoded), for scipy's whole interface."""
    if isinstance(matrix, CodedCsr):
        return matrix.decoded()
    if not isinstance(matrix, SmallCsr):
        return matrix
    import scipy.sparse as sp
    return sp.csr_matrix((matrix.data, matrix.indices, matrix.indptr), shape=matrix.shape,
                         copy=False)
