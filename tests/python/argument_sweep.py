"""Calls every function, method and constructor of robosandbox._robosandbox with None and with a wrong type in each
argument position (the other arguments plausible), once with plausible arguments only, and reads every property.
Run as a script by test_argument_sweep.py, in a folder of its own: it prints `CALL <what>` before each call and
`RESULT <json>` after it, so that a crash names the call that made it."""

import json
import re
import sys

import numpy as np

import robosandbox as rs
from robosandbox import _robosandbox as m
from robosandbox._arguments import _split_top_level as split_top_level

SIGNATURE = re.compile(r"^(?:\d+\. )?(?:[\w.]+)?\((.*)\) -> .*$")


def split_params(text):
    """The (name, annotation, has_default) of each parameter of a pybind11 signature."""
    params = []
    for p in split_top_level(text):
        name, _, rest = p.partition(": ")
        annotation, eq, _ = rest.partition(" = ")
        params.append((name, annotation, bool(eq)))
    return params


def signatures(fn):
    """Every overload's parameters, from the pybind11 docstring."""
    found = []
    for line in (fn.__doc__ or "").splitlines():
        match = SIGNATURE.match(line.strip())
        if match and "*args" not in line:
            found.append(split_params(match.group(1)))
    return found


def samples():
    arm = rs.toy_arm()
    builder = rs.ArticulationBuilder("swept")
    root = builder.create_link_builder()
    root.set_name("root")
    renderer = rs.Renderer(arm, samples=1)
    camera = rs.Camera(width=32, height=24)
    return {
        "Model": arm,
        "Pose": rs.Pose(),
        "World": rs.World(arm),
        "Camera": camera,
        "Renderer": renderer,
        "Image": renderer.render(camera),
        "ArticulationBuilder": builder,
        "LinkBuilder": root,
        "SymbolicPose": arm.symbolic_fk("end_effector"),
    }


def plausible(annotation, have):
    """A value of the annotated type: right in type, not always in value."""
    cls = annotation.rsplit(".", 1)[-1]
    if annotation.startswith("Optional["):
        return None
    if cls in have:
        return have[cls]
    table = {
        "float": 0.5,
        "int": 1,
        "bool": False,
        "str": "end_effector",
        "numpy.ndarray[numpy.float64[m, 1]]": np.zeros(3),
        "numpy.ndarray[numpy.float64[3, 1]]": np.zeros(3),
        "numpy.ndarray[numpy.float64[4, 1]]": np.array([1.0, 0, 0, 0]),
        "numpy.ndarray[numpy.float64[3, 3]]": np.eye(3),
        "numpy.ndarray[numpy.float64[4, 4]]": np.eye(4),
        "numpy.ndarray[numpy.float64[m, n]]": np.zeros((2, 3)),
        "List[str]": [],
        "List[List[float]]": [],
        "tuple": (),
        "list": [],
    }
    return table.get(annotation, [0.0, 0.0, 0.0])


def callables():
    """(name, function, is_method, is_constructor) of the module, its classes and so3."""
    for name in sorted(dir(m)):
        obj = getattr(m, name)
        if isinstance(obj, type):
            if issubclass(obj, BaseException):
                continue
            yield f"{name}.__init__", obj, False, True
            for attr, raw in sorted(vars(obj).items()):
                if attr.startswith("__") or isinstance(raw, property):
                    continue
                yield f"{name}.{attr}", getattr(obj, attr), not isinstance(raw, staticmethod), False
        elif callable(obj) and not name.startswith("_"):
            yield name, obj, False, False
    for name in sorted(dir(m.so3)):
        if not name.startswith("_"):
            yield f"so3.{name}", getattr(m.so3, name), False, False


def record(what, call):
    print("CALL " + what, flush=True)
    try:
        call()
        result = {"what": what, "raised": None}
    except Exception as e:  # noqa: BLE001 - every exception is recorded and judged by the test
        result = {"what": what, "raised": type(e).__name__, "message": str(e),
                  "value_or_type_error": isinstance(e, (TypeError, ValueError))}
    print("RESULT " + json.dumps(result), flush=True)


def main():
    have = samples()
    wrong = {"None": None, "object": object()}
    for cls_name, inst in have.items():
        for attr, raw in sorted(vars(type(inst)).items()):
            if isinstance(raw, property):
                record(f"{cls_name}.{attr} (property)", lambda a=attr, i=inst: getattr(i, a))
    for what, fn, is_method, is_ctor in callables():
        for params in signatures(fn.__init__ if is_ctor else fn):
            if (is_method or is_ctor) and params and params[0][0] == "self":
                params = params[1:]
            cls_name = what.split(".")[0]
            target = fn
            if is_method:
                self_value = have.get(cls_name)
                if self_value is None:
                    continue
                target = getattr(self_value, what.split(".")[1])
            args = [plausible(a, have) for _, a, _ in params]
            record(f"{what}(plausible)", lambda t=target, a=list(args): t(*a))
            for i, (name, _, _) in enumerate(params):
                for label, value in wrong.items():
                    bad = list(args)
                    bad[i] = value
                    record(f"{what}({name}={label})", lambda t=target, a=bad: t(*a))
            if is_method:  # None as self, through the class
                record(f"{what}(self=None)", lambda f=fn, a=list(args): f(None, *a))
    print("DONE", flush=True)


if __name__ == "__main__":
    sys.exit(main())
