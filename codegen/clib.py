"""Call the compiled generated C (``libmrpquad.so`` of the build folder) directly via ctypes.

No CasADi at call time: names, shapes and work sizes come from
``generated/c/manifest.json``.  Arguments are copied into preallocated
buffers, so a call allocates nothing but its result arrays::

    lib = CLibrary()
    ode = lib.function("plant_ode")
    xdot = ode(x, u, p)               # numpy array, shape (12,)
    F = lib.function("ekf_jacobian")(x, tau, tau_d, p)   # shape (6, 6)
"""
from __future__ import annotations

import ctypes
import json
from pathlib import Path

import numpy as np

from . import GENERATED

_dptr = ctypes.POINTER(ctypes.c_double)


class CFunction:
    """One generated function; ``f(*inputs)`` returns its outputs."""

    def __init__(self, lib: ctypes.CDLL, name: str, meta: dict) -> None:
        self.name = name
        self.meta = meta
        self._fn = getattr(lib, meta["symbol"])
        self._fn.restype = ctypes.c_int
        self._fn.argtypes = [ctypes.POINTER(_dptr), ctypes.POINTER(_dptr),
                             ctypes.POINTER(ctypes.c_int), _dptr, ctypes.c_int]
        self.in_shapes = [tuple(i["shape"]) for i in meta["inputs"]]
        self.out_shapes = [tuple(o["shape"]) for o in meta["outputs"]]
        self.in_names = [i["name"] for i in meta["inputs"]]
        self.out_names = [o["name"] for o in meta["outputs"]]
        self._in = [np.zeros(int(np.prod(s))) for s in self.in_shapes]
        self._out = [np.zeros(int(np.prod(s))) for s in self.out_shapes]
        self._arg = (_dptr * max(meta["sz_arg"], 1))()
        self._res = (_dptr * max(meta["sz_res"], 1))()
        for i, buf in enumerate(self._in):
            self._arg[i] = buf.ctypes.data_as(_dptr)
        for i, buf in enumerate(self._out):
            self._res[i] = buf.ctypes.data_as(_dptr)
        self._iw = (ctypes.c_int * max(meta["sz_iw"], 1))()
        self._w = (ctypes.c_double * max(meta["sz_w"], 1))()

    def c_call_parts(self) -> tuple:
        """``(function address, arg, res, iw, w)`` for C that calls this function
        itself with the same work arrays (``sim/fastloop.py``)."""
        addr = lambda x: ctypes.cast(x, ctypes.c_void_p).value  # noqa: E731
        return (addr(self._fn), addr(self._arg), addr(self._res), addr(self._iw),
                addr(self._w))

    @property
    def inputs(self) -> list[np.ndarray]:
        """The flat (column-major) input buffers that :meth:`run` reads."""
        return self._in

    @property
    def outputs(self) -> list[np.ndarray]:
        """The flat (column-major) output buffers that :meth:`run` writes."""
        return self._out

    def bind(self, kind: str, index: int, array: np.ndarray) -> None:
        """Point input (``kind="in"``) or output (``"out"``) ``index`` at ``array``,
        a contiguous float64 array of the right size (e.g. a slice of an FMU
        port's buffer), so that :meth:`run` reads or writes it in place.  The
        caller keeps ``array`` alive and must not let an output alias an input."""
        bufs, shapes, ptrs = ((self._in, self.in_shapes, self._arg) if kind == "in"
                              else (self._out, self.out_shapes, self._res))
        size = int(np.prod(shapes[index]))
        if array.dtype != np.float64 or array.size != size or not array.flags.c_contiguous:
            raise ValueError(f"{self.name}: {kind}put {index} needs a contiguous float64 "
                             f"array of {size} entries")
        bufs[index] = array
        ptrs[index] = array.ctypes.data_as(_dptr)

    def run(self) -> None:
        """Evaluate on the current :attr:`inputs` into :attr:`outputs` (no copies:
        for hot loops that fill the buffers themselves)."""
        if self._fn(self._arg, self._res, self._iw, self._w, 0) != 0:
            raise RuntimeError(f"{self.meta['symbol']} returned an error")

    def __call__(self, *args):
        if len(args) != len(self._in):
            raise TypeError(f"{self.name} takes {len(self._in)} inputs "
                            f"({', '.join(self.in_names)}), got {len(args)}")
        for buf, a, shape, name in zip(self._in, args, self.in_shapes, self.in_names):
            a = np.asarray(a, dtype=float)
            if a.size != buf.size:
                raise ValueError(f"{self.name}: input {name} must have {buf.size} entries "
                                 f"(shape {shape}), got shape {a.shape}")
            buf[:] = a.reshape(-1, order="F")  # CasADi is column-major
        if self._fn(self._arg, self._res, self._iw, self._w, 0) != 0:
            raise RuntimeError(f"{self.meta['symbol']} returned an error")
        outs = [b.reshape(s, order="F").copy() if s[1] != 1 else b.copy()
                for b, s in zip(self._out, self.out_shapes)]
        return outs[0] if len(outs) == 1 else tuple(outs)


class CLibrary:
    """``build/libmrpquad.so`` with the manifest of its functions."""

    _shared: "CLibrary | None" = None

    @classmethod
    def shared(cls) -> "CLibrary":
        """One instance per process of the library of the build folder, checked
        (:func:`codegen.ensure_built`) on first use only: for code that creates
        many short-lived users of it, e.g. the flights of a campaign worker."""
        if cls._shared is None:
            cls._shared = cls()
        return cls._shared

    def __init__(self, path: Path | None = None, manifest: Path | None = None) -> None:
        from . import ensure_built
        from .build import library_path
        if path is None:
            path = library_path(ensure_built())
        manifest = manifest or GENERATED / "c" / "manifest.json"
        self.path = Path(path)
        self.manifest = json.loads(Path(manifest).read_text())
        self._lib = ctypes.CDLL(str(self.path))
        self._cache: dict[str, CFunction] = {}

    def function(self, name: str, private: bool = False) -> CFunction:
        """The function ``name``; shared per library unless ``private`` (a caller
        that keeps state in the buffers, see :meth:`CFunction.run`, needs its own)."""
        if private or name not in self._cache:
            try:
                meta = self.manifest["functions"][name]
            except KeyError:
                raise KeyError(f"no generated function {name!r}; known: "
                               f"{', '.join(self.manifest['functions'])}") from None
            f = CFunction(self._lib, name, meta)
            if private:
                return f
            self._cache[name] = f
        return self._cache[name]

    @property
    def names(self) -> list[str]:
        return list(self.manifest["functions"])
