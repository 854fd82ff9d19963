"""`robosandbox view`'s player in headless Chromium: the mouse over a link shows that link's name, over nothing
no name. Driven through the DevTools protocol on a pipe (the driver of tools/bench/viewer_fps.py)."""
import json
import os
import subprocess
import sys
import time

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")
ROOT = os.environ.get("ROBOSANDBOX_SOURCE_DIR", "")
CHROMIUM = "/usr/bin/chromium"
sys.path.insert(0, os.path.join(ROOT, "tools", "bench"))
from viewer_fps import chromium_page  # noqa: E402

SCENE = """name: hovered
robot: {urdf: toy_arm}
world: {ground: {height: 0}}
bodies:
  - {name: crate, shape: box, size: [0.5, 0.5, 0.5], mass: 2, position: [1.5, -1.0, 0.25], color: [0.2, 0.6, 0.3, 1]}
cases:
  - {name: reach, drive: [1.2, 0.5, 0.4], duration: 1.0, log_every: 24}
"""


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    if not os.access(CHROMIUM, os.X_OK):
        pytest.skip(f"{CHROMIUM} is missing (bash tools/install_deps.sh --tests)")
    work = tmp_path_factory.mktemp("hover")
    (work / "hovered.yaml").write_text(SCENE)
    subprocess.run([CLI, "run", str(work / "hovered.yaml"), "--out", str(work / "out")], check=True,
                   stdout=subprocess.DEVNULL, cwd=work)
    subprocess.run([CLI, "view", str(work / "out" / "hovered"), "--case", "reach", "-o", str(work / "p.html")],
                   check=True, stdout=subprocess.DEVNULL, cwd=work)
    with chromium_page(CHROMIUM, f"file://{work}/p.html?t=0.5", 800, 600, str(work / "profile")) as (dt, session):
        deadline = time.monotonic() + 60
        while not evaluate(dt, session, "document.getElementById('poses').textContent"):
            assert time.monotonic() < deadline, "the page did not load in 60 s"
            time.sleep(0.2)
        yield dt, session


def evaluate(dt, session, expression):
    return dt.call("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                   session=session)["result"].get("value")


def hover_at(dt, session, x, y):
    """The name the page shows with the mouse at (x, y) px, or None."""
    dt.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y}, session=session)
    shown = evaluate(dt, session, "JSON.stringify([getComputedStyle(document.getElementById('hover')).display, "
                                  "document.getElementById('hover').textContent])")
    display, text = json.loads(shown)
    return text if display != "none" else None


def test_the_mouse_over_the_robot_shows_a_link_name_and_over_the_sky_none(page):
    dt, session = page
    data = json.loads(evaluate(dt, session, "document.getElementById('case-data').textContent"))
    named = set(data["links"]) | {"body/" + b for b in data["bodies"]}
    view = json.loads(evaluate(dt, session, "JSON.stringify((r => [r.left, r.top, r.width, r.height])("
                                            "document.querySelector('#view canvas').getBoundingClientRect()))"))
    left, top, width, height = view
    shown = set()
    for i in range(1, 24):
        for j in range(1, 18):
            name = hover_at(dt, session, left + width * i / 24, top + height * j / 18)
            if name is not None:
                assert name in named, f"the page named {name!r}, which is no link or body of the case"
                shown.add(name)
    links_shown = shown & set(data["links"])
    assert len(links_shown) >= 2, f"only {sorted(shown)} shown over a grid of the view"
    assert "body/crate" in shown
    # the top corners of the view look at the sky above the ground's horizon: no name
    assert hover_at(dt, session, left + 3, top + 3) is None
    assert hover_at(dt, session, left + width - 3, top + 3) is None
