"""One-line TypeErrors for arguments the compiled module cannot take.

pybind11 answers a call whose arguments it cannot convert with a TypeError listing every signature and the
values given, over several lines, and it hands None to a method as its `self` when called through the class.
`wrap_module` puts a thin wrapper around every function, method and constructor of the compiled module that
turns those into one line in the module's own words, naming the argument and what it expects:

    World.set_qpos(): q: expected a 1-D array of numbers, got None

The wrapper costs one Python call; a call whose arguments convert goes straight through.
"""

from __future__ import annotations

import functools
import numbers
import re
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

_OVERLOAD = re.compile(r"^\s*(?:\d+\. )?(?:[\w.]+)?\((.*)\)(?: -> .*)?$")
_ARRAY = re.compile(r"^numpy\.ndarray\[numpy\.float64\[(\w+), (\w+)\]\]$")
_PYBIND_FAILURE = ("incompatible function arguments", "incompatible constructor arguments")


def _split_top_level(text: str) -> List[str]:
    """`text` split at the commas outside brackets and quotes."""
    parts, depth, quote, current = [], 0, "", ""
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "[({":
            depth += 1
        elif ch in "])}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
            continue
        current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


Param = Tuple[str, str, bool]  # name, annotation, has a default


def _overloads(message: str) -> List[List[Param]]:
    """The signatures pybind11 lists in its message, as (name, annotation, has_default) per parameter."""
    found: List[List[Param]] = []
    lines = message.splitlines()[1:]
    for line in lines:
        if line.startswith("Invoked with"):
            break
        match = _OVERLOAD.match(line)
        if not match:
            continue
        params: List[Param] = []
        for part in _split_top_level(match.group(1)):
            if part in ("*args", "**kwargs"):
                continue
            name, _, rest = part.partition(": ")
            annotation, eq, _ = rest.partition(" = ")
            params.append((name, annotation, bool(eq)))
        found.append(params)
    return found


def _describe(annotation: str) -> str:
    """What an annotation asks for, in words."""
    if annotation.startswith("Optional[") and annotation.endswith("]"):
        return _describe(annotation[9:-1]) + " or None"
    array = _ARRAY.match(annotation)
    if array:
        rows, cols = array.groups()
        if cols == "1":
            return "a 1-D array of numbers" if rows == "m" else f"{rows} numbers"
        if rows.isdigit() and cols.isdigit():
            return f"a {rows}x{cols} array of numbers"
        return "a 2-D array of numbers"
    words = {
        "float": "a number",
        "int": "an integer",
        "bool": "True or False",
        "str": "a string",
        "List[str]": "a list of strings",
        "List[float]": "a list of numbers",
        "List[List[float]]": "a list of lists of numbers",
        "tuple": "a tuple",
        "list": "a list",
        "dict": "a dict",
    }
    if annotation in words:
        return words[annotation]
    if annotation.startswith("robosandbox._robosandbox."):
        return "a robosandbox." + annotation.rsplit(".", 1)[1]
    return annotation


def _fits(annotation: str, value: Any) -> bool:
    """Whether pybind11 could convert `value` for `annotation` (as far as its type, not its values, tells)."""
    if annotation.startswith("Optional[") and annotation.endswith("]"):
        return value is None or _fits(annotation[9:-1], value)
    if annotation in ("object", "bool") and value is None:
        return True
    if annotation == "object":
        return True
    if value is None:
        return False
    if annotation == "float":
        return isinstance(value, numbers.Real) or hasattr(value, "__float__")
    if annotation == "int":
        return isinstance(value, numbers.Integral) or hasattr(value, "__index__")
    if annotation == "bool":  # pybind11 converts None, numbers and numpy's bools too
        return value is None or isinstance(value, numbers.Number) or type(value).__name__ == "bool_"
    if annotation == "str":
        return isinstance(value, str)
    if annotation.startswith("List["):  # any sequence, numpy arrays included
        if isinstance(value, (str, bytes)) or not (isinstance(value, Sequence) or hasattr(value, "__array__")):
            return False
        return all(_fits(annotation[5:-1], v) for v in value)
    array = _ARRAY.match(annotation)
    if array:
        import numpy as np

        try:
            a = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            return False
        rows, cols = array.groups()
        want = 1 if cols == "1" else 2
        if a.ndim == 2 and cols == "1" and a.shape[1] == 1:
            a = a[:, 0]
        if a.ndim != want:
            return False
        return (not rows.isdigit() or a.shape[0] == int(rows)) and (
            want == 1 or not cols.isdigit() or a.shape[1] == int(cols))
    if annotation.startswith("robosandbox._robosandbox."):  # the class or a subclass of it
        return any(c.__name__ == annotation.rsplit(".", 1)[1] for c in type(value).__mro__)
    return True


def _got(value: Any) -> str:
    """The value a message says it got: None, a type name, an array's shape."""
    if value is None:
        return "None"
    shape = getattr(value, "shape", None)
    if isinstance(shape, tuple):
        return f"an array of shape {shape}"
    kind = type(value)
    module = kind.__module__
    if module == "builtins":
        return kind.__qualname__
    if module == "robosandbox._robosandbox":
        return "robosandbox." + kind.__qualname__
    return f"{module}.{kind.__qualname__}"


def _explain(what: str, params: List[Param], args: Sequence[Any], kwargs: Dict[str, Any]) -> Optional[str]:
    """The one-line reason one overload does not take (args, kwargs), or None if it seems to."""
    names = [p[0] for p in params]
    shown = [n for n in names if n != "self"]
    if len(args) > len(params):
        extra = len(params) - len(shown)  # self
        return f"{what}: takes at most {len(shown)} arguments, got {len(args) - extra}"
    for key in kwargs:
        if key not in names:
            return f"{what}: unexpected argument '{key}' (it takes {', '.join(shown) or 'none'})"
    bound: Dict[str, Any] = dict(zip(names, args))
    for key, value in kwargs.items():
        if key in bound:
            return f"{what}: argument '{key}' given twice"
        bound[key] = value
    for name, annotation, has_default in params:
        if name not in bound:
            if not has_default:
                return f"{what}: missing argument '{name}' ({_describe(annotation)})"
            continue
        if not _fits(annotation, bound[name]):
            return f"{what}: {name}: expected {_describe(annotation)}, got {_got(bound[name])}"
    return None


def _one_line(what: str, message: str, args: Sequence[Any], kwargs: Dict[str, Any]) -> str:
    overloads = _overloads(message)
    reasons = [r for r in (_explain(what, p, args, kwargs) for p in overloads) if r]
    if reasons and len(reasons) == len(overloads):
        return reasons[0] if len(reasons) == 1 else reasons[0] + f" (or {len(reasons) - 1} other signatures)"
    return f"{what}: the arguments do not fit its signature"


def _wrap(fn: Callable[..., Any], what: str, self_type: Optional[type], constructor: bool = False) -> Callable[..., Any]:
    """`fn` with pybind11's conversion failures (and None as self) turned into one-line TypeErrors."""

    @functools.wraps(fn)
    def call(*args: Any, **kwargs: Any) -> Any:
        if self_type is not None and (not args or not isinstance(args[0], self_type)):
            got = _got(args[0]) if args else "nothing"
            raise TypeError(f"{what}: self: expected a robosandbox.{self_type.__name__}, got {got}")
        try:
            return fn(*args, **kwargs)
        except TypeError as e:
            message = str(e)
            first = message.split("\n", 1)[0]
            if not any(failure in first for failure in _PYBIND_FAILURE):
                raise
            # pybind11 lists a method's self among its parameters, not a constructor's
            given = args[1:] if constructor else args
            raise TypeError(_one_line(what, message, given, kwargs)) from None

    return call


def wrap_module(module: Any) -> None:
    """Wraps every public function of `module` and every method, static method and constructor of its classes."""
    for name in dir(module):
        obj = getattr(module, name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            _wrap_class(obj)
        elif callable(obj) and not name.startswith("_") and type(obj).__name__ == "builtin_function_or_method":
            setattr(module, name, _wrap(obj, f"{name}()", None))


def _wrap_class(cls: type) -> None:
    # operators and the pickle protocol are left as they are: operators answer NotImplemented
    for attr, raw in list(vars(cls).items()):
        if (attr.startswith("__") and attr != "__init__") or isinstance(raw, property):
            continue
        what = f"{cls.__name__}.{attr}()" if attr != "__init__" else f"{cls.__name__}()"
        if isinstance(raw, staticmethod):
            setattr(cls, attr, staticmethod(_wrap(raw.__func__, what, None)))
        elif type(raw).__name__ == "instancemethod":
            setattr(cls, attr, _wrap(getattr(cls, attr), what, cls, constructor=attr == "__init__"))
