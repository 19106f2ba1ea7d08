# SPDX-License-Identifier: GPL-3.0-or-later
"""Python types made from the C types that cffi parsed out of sqwell.h.

Nothing here lists a field by hand: a field added to a struct in the
header appears in its dataclass and numpy dtype at the next build.

  - every C enum becomes an IntEnum: `sqw_branch` -> Branch, with the
    members' common prefix dropped (SQW_BRANCH_UPPER -> Branch.UPPER);
  - every C struct becomes a frozen dataclass with the C field names:
    `sqw_steady` -> Steady, compared by value (by identity where a field
    is an array, e.g. Stability).  A field named like a Python keyword
    gets a '_' (`lambda` -> `lambda_`); an enum field holds its IntEnum, a
    field typed _Bool, or int and documented as a truth value ("1 if ...",
gen_decls.py's TRUTH_FIELDS), a bool, sqw_complex a Python complex, an array a
    numpy array (sqw_complex[3] -> complex128), and a double that is NaN
    (the header's "NaN if none", e.g. T_lb) holds None;
  - the reserved tail of a struct (sqwell.h, "ABI policy") is layout, not
    data: it is in no dataclass nor result dtype;
  - dtype(name) is the numpy dtype with the C layout of a struct, so that
    a numpy array can be handed to C as a `name *` buffer (flow_curve).
"""

import dataclasses
import enum
import keyword
import math


class _Numpy:
    """numpy, imported at first use: the scalar functions (critical_point,
    steady, ...) need none, so they work under an interpreter without it."""

    def __getattr__(self, name):
        try:
            import numpy
        except ImportError as exc:
            from ._lib import missing
            raise missing("numpy", "python3-numpy") from exc
        return getattr(numpy, name)


np = _Numpy()

# the ABI's room to grow (sqwell.h, "ABI policy"): layout, not data
RESERVED = "reserved"


def data_fields(ctype):
    """The (name, CField) pairs of a struct, its reserved tail left out."""
    return [(f, cf) for f, cf in ctype.fields if f != RESERVED]
# C types with no Python class of their own
_SKIP = frozenset({"sqw_error", "sqw_model", "sqw_complex", "sqw_md"})


def camel(cname):
    """'struct sqw_evolve_stop' -> 'EvolveStop'."""
    base = cname.split()[-1]
    base = base[4:] if base.startswith("sqw_") else base
    return "".join(w[:1].upper() + w[1:] for w in base.split("_"))


def pyname(field):
    """The Python name of a C field: a keyword gets a '_' (lambda_)."""
    return field + "_" if keyword.iskeyword(field) else field


def _enum_class(ctype):
    names = dict(ctype.elements)  # value -> C name
    parts = [n.split("_") for n in names.values()]
    k = 0  # the number of '_'-separated words all the names share
    while all(len(p) > k + 1 and p[k] == parts[0][k] for p in parts):
        k += 1
    members = [("_".join(n.split("_")[k:]), v) for v, n in sorted(names.items())]
    cls = enum.IntEnum(camel(ctype.cname), members)
    cls.__doc__ = "The C enum %s (sqwell.h)." % ctype.cname
    return cls


class Types:
    """Holds the enums, dataclasses and dtypes of one parsed header."""

    def __init__(self, ffi, truth_fields=()):
        self.ffi = ffi
        self.truth = frozenset(truth_fields)
        self.enums = {}     # 'sqw_branch' -> Branch
        self.classes = {}   # 'sqw_steady' -> Steady
        self._dtypes = {}
        typedefs = ffi.list_types()[0]
        enum_types = [ffi.typeof(n) for n in typedefs if ffi.typeof(n).kind == "enum"]
        enum_types.append(ffi.typeof("enum sqw_status"))
        for t in enum_types:
            self.enums[self._key(t)] = _enum_class(t)
        for n in typedefs:
            t = ffi.typeof(n)
            # opaque structs (sqw_tables) have no fields: nothing to wrap
            if t.kind == "struct" and n not in _SKIP and t.fields is not None:
                self.classes[n] = self._dataclass(n, t)

    @staticmethod
    def _key(ctype):
        return ctype.cname.split()[-1]

    def _dataclass(self, name, ctype):
        fields = [(pyname(f), object) for f, _ in data_fields(ctype)]
        # numpy fields make == ambiguous: such classes compare by identity
        arrays = any(ft.type.kind == "array" for _, ft in data_fields(ctype))
        cls = dataclasses.make_dataclass(camel(name), fields, frozen=True, eq=not arrays)
        cls.__doc__ = ("The C struct %s (sqwell.h, where each field is documented): %s."
                       % (name, ", ".join(f for f, _ in data_fields(ctype))))
        cls.__module__ = "sqwell"
        return cls

    # ---- cdata -> Python ------------------------------------------------

    def convert(self, cdata, ctype, field=None):
        """The Python value of cdata (a struct, array or scalar); field:
        "struct.field" where cdata is a field of a struct."""
        kind = ctype.kind
        if kind == "struct":
            key = self._key(ctype)
            if key == "sqw_complex":
                return complex(cdata.re, cdata.im)
            cls = self.classes[key]
            return cls(**{pyname(f): self.convert(getattr(cdata, f), ft.type, key + "." + f)
                          for f, ft in data_fields(ctype)})
        if kind == "array":
            buf = self.ffi.buffer(cdata)
            item = ctype.item
            while item.kind == "array":
                item = item.item
            if item.kind == "struct" and self._key(item) == "sqw_complex":
                return np.frombuffer(buf, np.complex128).reshape(_shape(ctype)).copy()
            return np.frombuffer(buf, self.dtype_of(item)).reshape(_shape(ctype)).copy()
        if kind == "enum":
            return self.enums[self._key(ctype)](cdata)
        if field in self.truth or kind == "primitive" and ctype.cname == "_Bool":
            return bool(cdata)
        if isinstance(cdata, float) and math.isnan(cdata):
            return None
        return cdata

    # ---- numpy dtypes with the C layout ---------------------------------

    def dtype_of(self, ctype):
        """The numpy dtype laid out as ctype (struct, array, enum, scalar)."""
        key = ctype.cname
        if key in self._dtypes:
            return self._dtypes[key]
        size = self.ffi.sizeof(ctype)
        if ctype.kind == "struct":
            dt = np.dtype({"names": [f for f, _ in ctype.fields],
                           "formats": [self.dtype_of(ft.type) for _, ft in ctype.fields],
                           "offsets": [ft.offset for _, ft in ctype.fields],
                           "itemsize": size})
        elif ctype.kind == "array":
            dt = np.dtype((self.dtype_of(ctype.item), (ctype.length,)))
        elif ctype.kind == "enum" or ctype.cname in ("int", "long", "short", "signed char"):
            dt = np.dtype("i%d" % size)
        elif ctype.cname in ("size_t", "unsigned int", "unsigned long", "uint64_t", "uint32_t"):
            dt = np.dtype("u%d" % size)
        elif ctype.cname in ("double", "float"):
            dt = np.dtype("f%d" % size)
        elif ctype.cname == "_Bool":
            dt = np.dtype("u%d" % size)
        elif ctype.cname == "char":
            dt = np.dtype("S1")
        else:
            raise TypeError("sqwell: no numpy dtype for C type %s" % ctype.cname)
        self._dtypes[key] = dt
        return dt

    def dtype(self, name):
        """The C-layout dtype of the struct typedef `name`."""
        return self.dtype_of(self.ffi.typeof(name))

    def result_dtype(self, name, extra=()):
        """A packed dtype with the data fields of struct `name` (truth
        values as numpy bool, no reserved tail), then the (name, dtype) pairs in
        extra."""
        c = self.dtype(name)
        key = self._key(self.ffi.typeof(name))
        fields = [(f, np.bool_ if key + "." + f in self.truth or ft.type.cname == "_Bool"
                   else c.fields[f][0])
                  for f, ft in data_fields(self.ffi.typeof(name))]
        return np.dtype(fields + list(extra))


def _shape(ctype):
    shape = []
    while ctype.kind == "array":
        shape.append(ctype.length)
        ctype = ctype.item
    return tuple(shape)
