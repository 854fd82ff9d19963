"""The type stubs (python/robosandbox/**/*.pyi) name what the package binds, no more and no less, and type the
examples well enough for mypy --strict."""

import __future__

import ast
import dataclasses
import glob
import importlib
import importlib.util
import inspect
import os
import subprocess
import sys
import types

import pytest

import robosandbox as rs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUB_ROOT = os.path.join(ROOT, "python")  # the stubs as written, not the build tree's copies of them
PACKAGE = "robosandbox"

# What is compared, and what is skipped:
# - Names that start with "_" at module level, both ways: the module's are its own machinery (_compiled,
#   _wrap_module, the submodules _arguments and _build), the stubs' are their type aliases and TypedDicts.
# - Dunder names (__doc__, __file__, __version__, ...) at module level: ModuleType's stub types them already.
#   __all__ is compared on its own, as lists of names.
# - Imported names that the package does not own (numpy as np, csv, dataclass, typing's names; the
#   `annotations` a __future__ import leaves behind), in the modules; in the stubs, imports that do not re-export
#   (only `from M import X as X`, `from M import *` and names in __all__ re-export, as mypy reads a stub).
# - In classes, names that start with "_pybind11" (pybind11's own, on every class of some versions) and the
#   dunders in IMPLIED_DUNDERS: every object has them, typed as object's stub types them (repr, str, pickling),
#   so the stubs leave them out. Other dunders are compared when callable (a constructor, operators, __copy__);
#   data dunders (__doc__, __module__, __dict__, __hash__ = None, a dataclass's fields table) are not. Nor are
#   slot wrappers, the C slots Python fills in for a class: pybind11 gives a class without a constructor an
#   __init__ slot that raises TypeError, which the stubs write as `def __init__(self, *args: Never, **kwargs:
#   Never)` (see no_constructor); neither side counts it as an __init__.
# - The members of bases that the package does not define (object, pybind11_object, ValueError): typeshed types
#   them; a stub class collects its bases' members when the stub defines those bases.
IMPLIED_DUNDERS = {"__repr__", "__str__", "__getstate__", "__setstate__", "__reduce__", "__reduce_ex__",
                   "__init_subclass__", "__subclasshook__", "__format__", "__sizeof__", "__dir__"}
# attributes an instance gets that its class does not show: a way to make an instance, by class name
INSTANCE_SAMPLES = {
    "RobotFileError": lambda: raised(rs.RobotFileError, rs.load_urdf, "/nonexistent/robot.urdf"),
    "SceneError": lambda: raised(rs.SceneError, rs.load_scene, "/nonexistent/scene.yaml"),
}


def raised(kind, call, *args):
    """The exception of type `kind` that call(*args) raises."""
    with pytest.raises(kind) as info:
        call(*args)
    return info.value


# --- the modules ---------------------------------------------------------------------------------------------

def module_kind(obj):
    if inspect.ismodule(obj):
        return "module"
    if inspect.isclass(obj):
        return "class"
    if callable(obj):
        return "function"
    return "constant"


def owned(obj):
    """Whether the package defines `obj` (rather than importing it from elsewhere)."""
    if inspect.ismodule(obj):
        return obj.__name__.startswith(PACKAGE + ".")
    if inspect.isclass(obj) or callable(obj):
        return getattr(obj, "__module__", "").split(".")[0] == PACKAGE
    return not isinstance(obj, __future__._Feature)


def module_names(module):
    """The public names of a module of the package: name -> object."""
    return {name: obj for name, obj in vars(module).items() if not name.startswith("_") and owned(obj)}


def kept_member(name, value):
    if name.startswith("_pybind11") or isinstance(value, types.WrapperDescriptorType):
        return False
    if name.startswith("__") and name.endswith("__"):
        return name not in IMPLIED_DUNDERS and callable(value)
    return True


def class_members(cls):
    """The public members of a class of the package, its package-defined bases' included."""
    names = set()
    for klass in cls.__mro__:
        if klass.__module__.split(".")[0] != PACKAGE:
            continue
        generated = {"__init__", "__eq__"} if dataclasses.is_dataclass(klass) else set()
        names |= {n for n, v in vars(klass).items() if kept_member(n, v) and n not in generated}
    if dataclasses.is_dataclass(cls):
        names |= {f.name for f in dataclasses.fields(cls)}
    if cls.__name__ in INSTANCE_SAMPLES:
        names |= set(vars(INSTANCE_SAMPLES[cls.__name__]()))
    return names


# --- the stubs -----------------------------------------------------------------------------------------------

def stub_file(module_name):
    """The stub of a module of the package ("robosandbox._robosandbox.so3"), or None."""
    base = os.path.join(STUB_ROOT, *module_name.split("."))
    for path in (base + ".pyi", os.path.join(base, "__init__.pyi")):
        if os.path.exists(path):
            return path
    return None


class Stub:
    """One stub file read with ast: its public top-level names, each a definition or a re-export."""

    def __init__(self, module_name):
        self.module_name = module_name
        self.path = stub_file(module_name)
        self.tree = ast.parse(open(self.path).read(), self.path)
        self.package = module_name if self.path.endswith("__init__.pyi") else module_name.rpartition(".")[0]
        self.defs = {}  # name -> ClassDef, FunctionDef or the assignment
        self.reexports = {}  # name -> (module, name there)
        self.all = None
        self.stars = []  # the modules of `from M import *`
        imports = {}
        for node in self.tree.body:
            if isinstance(node, ast.ClassDef):
                self.defs[node.name] = node
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                self.defs.setdefault(node.name, node)  # overloads share one name
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                for target in node.targets if isinstance(node, ast.Assign) else [node.target]:
                    if isinstance(target, ast.Name):
                        if target.id == "__all__":
                            self.all = ast.literal_eval(node.value)
                        self.defs[target.id] = node
            elif isinstance(node, ast.ImportFrom):
                source = self.absolute(node)
                if node.names[0].name == "*":  # a stub's star import re-exports the public names of its source
                    self.stars.append(source)
                    continue
                for alias in node.names:
                    imports[alias.asname or alias.name] = (source, alias.name)
                    if alias.asname == alias.name:
                        self.reexports[alias.name] = (source, alias.name)
        for name in self.all or []:
            if name in imports:
                self.reexports[name] = imports[name]

    def absolute(self, node):
        if not node.level:
            return node.module
        parts = self.package.split(".")
        base = ".".join(parts[: len(parts) - node.level + 1])
        return f"{base}.{node.module}" if node.module else base

    def names(self):
        names = {n for n in (*self.defs, *self.reexports) if not n.startswith("_")}
        for source in self.stars:
            names |= read_stub(source).names()
        return names

    def resolve(self, name):
        """What a public name stands for: ("module", module name), ("class", Stub, ClassDef), ("function",) or
        ("constant",); None when a re-export points at nothing."""
        if name in self.reexports:
            source, there = self.reexports[name]
            if stub_file(f"{source}.{there}"):
                return ("module", f"{source}.{there}")
            if not stub_file(source):
                return None
            target = read_stub(source)
            return target.resolve(there) if there in target.defs or there in target.reexports else None
        if name not in self.defs:
            source = next(s for s in self.stars if name in read_stub(s).names())
            return read_stub(source).resolve(name)
        node = self.defs[name]
        if isinstance(node, ast.ClassDef):
            return ("class", self, node)
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            return ("function",)
        return ("constant",)

    def members(self, node):
        """The members a stub class declares, its stub-defined bases' included."""
        names = set()
        for item in node.body:
            if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                if not no_constructor(item):
                    names.add(item.name)
            elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                names.add(item.target.id)
            elif isinstance(item, ast.Assign):  # an alias of a method (inverse = inv), or a class attribute
                names |= {t.id for t in item.targets if isinstance(t, ast.Name)}
            elif isinstance(item, ast.ClassDef):
                names.add(item.name)
        methods = {i.name for i in node.body if isinstance(i, (ast.FunctionDef, ast.AsyncFunctionDef))}
        names = {n for n in names if not n.startswith("_pybind11")
                 and not (n.startswith("__") and n.endswith("__") and (n in IMPLIED_DUNDERS or n not in methods))}
        for base in node.bases:
            if isinstance(base, ast.Name) and isinstance(self.defs.get(base.id), ast.ClassDef):
                names |= self.members(self.defs[base.id])
        return names


def no_constructor(function):
    """`def __init__(self, *args: Never, **kwargs: Never)`: the stubs' way to say a class has none (calling it
    raises TypeError), where the class at runtime has no __init__ of its own."""
    a = function.args
    never = [p for p in (a.vararg, a.kwarg) if p is not None and isinstance(p.annotation, ast.Name)
             and p.annotation.id == "Never"]
    return function.name == "__init__" and len(never) == 2 and len(a.args) == 1 and not a.kwonlyargs


_stubs = {}


def read_stub(module_name):
    if module_name not in _stubs:
        _stubs[module_name] = Stub(module_name)
    return _stubs[module_name]


# --- the comparison ------------------------------------------------------------------------------------------

def differences():
    """Every difference between the package and its stubs, each a line naming the module and the name."""
    found = []
    seen_classes, seen_modules = set(), set()

    def where(stub):
        return f"({stub.module_name}, {os.path.relpath(stub.path, ROOT)})"

    def compare_module(module, stub):
        if module in seen_modules:
            return
        seen_modules.add(module)
        bound, stubbed = module_names(module), stub.names()
        for name in sorted(set(bound) - stubbed):
            if module_kind(bound[name]) == "module" and stub_file(bound[name].__name__):
                compare_module(bound[name], read_stub(bound[name].__name__))  # a submodule the stubs have
                continue
            found.append(f"in the module, not the stub: {name} {where(stub)}")
        for name in sorted(stubbed - set(bound)):
            found.append(f"in the stub, not the module: {name} {where(stub)}")
        for name in sorted(stubbed & set(bound)):
            obj, entry = bound[name], stub.resolve(name)
            if entry is None:
                found.append(f"the stub re-exports {name} from a stub that does not define it {where(stub)}")
                continue
            kind = module_kind(obj)
            if kind != entry[0]:
                found.append(f"a {kind} in the module, a {entry[0]} in the stub: {name} {where(stub)}")
            elif kind == "module":
                compare_module(obj, read_stub(entry[1]))
            elif kind == "class" and obj not in seen_classes:
                seen_classes.add(obj)
                compare_class(obj, *entry[1:])

    def compare_class(cls, stub, node):
        bound, stubbed = class_members(cls), stub.members(node)
        for name in sorted(bound - stubbed):
            found.append(f"in the module, not the stub: {cls.__name__}.{name} {where(stub)}")
        for name in sorted(stubbed - bound):
            found.append(f"in the stub, not the module: {cls.__name__}.{name} {where(stub)}")

    # the package, and the compiled module its stub describes (private by name, its classes public through the
    # package)
    for module_name in (PACKAGE, f"{PACKAGE}._robosandbox"):
        compare_module(importlib.import_module(module_name), read_stub(module_name))
    return found


def test_every_name_the_package_binds_is_in_the_stubs_and_every_name_in_the_stubs_is_bound():
    found = differences()
    assert not found, "the stubs do not match the package:\n" + "\n".join(found)


def test_the_stubs_all_lists_the_names_the_packages_all_lists():
    for module_name in (PACKAGE, f"{PACKAGE}._robosandbox", f"{PACKAGE}._robosandbox.so3", f"{PACKAGE}.poselog"):
        module, stub = importlib.import_module(module_name), read_stub(module_name)
        bound, stubbed = getattr(module, "__all__", None), stub.all
        if bound is None or stubbed is None:
            assert bound is stubbed, f"{module_name}: __all__ in only one of the module and its stub"
            continue
        missing, extra = sorted(set(bound) - set(stubbed)), sorted(set(stubbed) - set(bound))
        assert not missing and not extra, (
            f"{module_name}.__all__: in the module, not the stub: {missing}; in the stub, not the module: {extra}")


def test_the_comparison_names_a_method_missing_from_the_stub_and_names_only_the_stub_has(monkeypatch):
    name = f"{PACKAGE}._robosandbox"
    stub = Stub(name)  # a copy to change, in place of the one read
    monkeypatch.setitem(_stubs, name, stub)
    world = stub.defs["World"]
    world.body = [i for i in world.body if getattr(i, "name", None) != "add_body"]
    world.body.append(ast.parse("def no_such_method(self) -> None: ...").body[0])
    stub.defs["no_such_function"] = ast.parse("def no_such_function() -> None: ...").body[0]
    found = differences()
    assert any(line.startswith("in the module, not the stub: World.add_body ") for line in found), found
    assert any(line.startswith("in the stub, not the module: World.no_such_method ") for line in found), found
    assert any(line.startswith("in the stub, not the module: no_such_function ") for line in found), found


def test_the_examples_pass_mypy_strict_against_the_stubs():
    if importlib.util.find_spec("mypy") is None:
        pytest.skip(f"mypy is not importable by {sys.executable} (Debian: apt-get install python3-mypy, or "
                    "tools/install_deps.sh --tests)")
    examples = sorted(glob.glob(os.path.join(ROOT, "examples", "*.py")))
    env = dict(os.environ, MYPYPATH=STUB_ROOT)
    done = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental", "--cache-dir", os.devnull,
                           *examples], capture_output=True, text=True, env=env, cwd=ROOT)
    assert done.returncode == 0, done.stdout + done.stderr
