"""Per-point parameters for the batched kernel, at no cost where they are uniform.

A :class:`~.types.LandingModel` passed to :func:`.batch.integrate_points` may
hold, in any float field, a 1-D array of one value per landing instead of a
number. Two layouts are used (:func:`.types.every_field_per_lane`, solve/kernels.py): every
float field a number, which the compiler keeps in registers with its
reciprocals taken once, or every float field an array, whichever parameters
vary, so that one kernel serves any parameter axes, campaign inputs or
analysis inputs. numba compiles a kernel per layout and kind of model.

Three helpers carry a model through the kernel; each has a plain Python
version (for reading) and a compiled one generated from the model's numba
type:

- :func:`lane_storage` ``(p, lanes)``: the model with each array field replaced
  by an empty array of one value per lane;
- :func:`store_lane` ``(lanes_p, p, point, lane)``: point ``point``'s values
  into lane ``lane``;
- :func:`lane_model` ``(lanes_p, lane)``: the model of one lane, numbers only,
  which the right-hand side (rhs.py) takes as it always has.

Each lane's values are the point's own, read without arithmetic, so a point
integrates to the same bits whether its parameters came as numbers or in an
array, and whatever its neighbours in the batch.
"""

import numpy as np

from ._jit import numba, overload  # numba as _jit configures it


def lane_storage(p, lanes):
    """Per-lane room for the varying fields of ``p``; its numbers kept as they are."""
    return type(p)(*(np.empty(lanes) if np.ndim(v) else v for v in p))


def store_lane(lanes_p, p, point, lane):
    """Copy landing ``point``'s values of the varying fields into ``lane``."""
    for stored, value in zip(lanes_p, p, strict=True):
        if np.ndim(value):
            stored[lane] = value[point]


def lane_model(lanes_p, lane):
    """The model of one lane: every field a number."""
    return type(lanes_p)(*(v[lane] if np.ndim(v) else v for v in lanes_p))


def _varying(model_type):
    """The field names of a NamedTuple type, and whether each is an array."""
    return [
        (name, isinstance(kind, numba.types.Array))
        for name, kind in zip(model_type.fields, model_type.types, strict=True)
    ]


def _compiled(name, arguments, body, model_type):
    # The body names the model's class as `Model`: a NamedTuple class built in
    # compiled code takes its fields positionally.
    namespace = {"np": np, "Model": model_type.instance_class}
    exec(f"def {name}({arguments}):\n    {body}\n", namespace)  # noqa: S102 - our own text
    return namespace[name]


@overload(lane_storage, inline="always")
def _lane_storage(p, lanes):
    fields = ", ".join("np.empty(lanes)" if varies else f"p.{name}" for name, varies in _varying(p))
    return _compiled("lane_storage", "p, lanes", f"return Model({fields})", p)


# Not inline="always": numba's inlining of an overload drops its stores
# into arrays (found by tests/core/test_lanes.py). Called once per landing.
@overload(store_lane)
def _store_lane(lanes_p, p, point, lane):
    copies = [f"lanes_p.{name}[lane] = p.{name}[point]" for name, v in _varying(p) if v]
    return _compiled("store_lane", "lanes_p, p, point, lane", "\n    ".join(copies) or "pass", p)


# Inlined by LLVM, not in numba's IR: taken at every stage of every lane, it
# was the per-lane kernel's largest copy of IR to type; its code is straight,
# so the reference counts of the arrays it reads pair up and are dropped.
@overload(lane_model, jit_options={"forceinline": True})
def _lane_model(lanes_p, lane):
    if not any(varies for _, varies in _varying(lanes_p)):
        return lambda lanes_p, lane: lanes_p
    fields = ", ".join(
        f"lanes_p.{name}[lane]" if varies else f"lanes_p.{name}"
        for name, varies in _varying(lanes_p)
    )
    return _compiled("lane_model", "lanes_p, lane", f"return Model({fields})", lanes_p)
