"""`robosandbox run` killed with SIGKILL at random moments of a batch, then resumed.

Every file a run writes goes to a temporary name beside it ("NAME.tmp.XXXXXX", mkstemp's six characters; see
io/atomic_file.cpp and the video writer in image/video.cpp), inside the scene's staging folder
(SCENE/.run.tmp.XXXXXX), is fsynced and renamed into place, the staged files are moved into the scene's folder
once the scene is done, and a scene's summary.json is moved last. So after a `kill -9` at any moment, every file present under --out, temporaries
aside, must be the very file a clean run writes, and `--resume` must finish the batch with the clean run's
bytes. The batch: the repository's example scenes (snapshots from two cameras, poses and joint logs, plots,
free bodies, a floating base) and a small scene of its own with contacts and a video.

The comparison with the clean run is byte for byte, summary.json included: two clean runs into different
folders with different -j write identical files (the summaries hold no timings and no absolute paths), which
the first test checks, so there is no field to leave out.
"""

import os
import random
import re
import shutil
import signal
import subprocess
import time

import pytest

SOURCE_DIR = os.environ.get("ROBOSANDBOX_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLE_SCENES = ["playground.yaml", "seven_dof_trajectory.yaml", "toy_arm_fig2.yaml", "toy_arm_sweep.yaml",
                  "toy_car_drive.yaml"]
# contacts.csv and an .mp4, which the examples do not write
FILMED_DROP = """\
name: filmed_drop
robot:
  urdf: toy_arm
world:
  ground: {}
bodies:
  - {name: crate, shape: box, size: [0.4, 0.4, 0.4], position: [2, -2, 1]}
  - {name: ball, shape: sphere, radius: 0.15, position: [2.6, -2, 1.5], restitution: 0.5}
cases:
  - name: drop
    set: [0, 0, 0]
    duration: 1.0
    log_every: 12
    snapshots: {at_end: true}
    video: {fps: 15}
cameras:
  - {name: side, position: [6, -6, 3], look_at: [2, -2, 0.5], up: [0, 0, 1], fov: 45, width: 320, height: 240}
output:
  contacts: true
  joint_states: true
  images: true
"""
JOBS = "2"
# the seed of the kill moments; set ROBOSANDBOX_KILL_SEED to try others
SEED = int(os.environ.get("ROBOSANDBOX_KILL_SEED", "20261222"))
# runs of consecutive kills, each followed by one --resume to completion: single kills, and a task killed,
# requeued (--resume) and killed again before it is let finish
KILL_ROUNDS = [1, 1, 1, 1, 1, 2, 4]
MIN_KILLS = 10
MAX_ATTEMPTS = 30  # bounds the runtime should kills keep missing
TEMPORARY = re.compile(r"^(.+)\.tmp\.[A-Za-z0-9]{6}$")


def cli():
    exe = os.environ.get("ROBOSANDBOX_CLI")
    if not exe:
        pytest.skip("ROBOSANDBOX_CLI is not set (run through ctest)")
    return exe


class Batch:
    """The scene files in a folder of their own, and how to run them."""

    def __init__(self, root):
        self.root = str(root)
        self.exe = cli()
        scenes = os.path.join(self.root, "scenes", "examples")
        os.makedirs(scenes)
        # the scenes find their URDFs at ../../assets, as in the repository
        shutil.copytree(os.path.join(SOURCE_DIR, "assets"), os.path.join(self.root, "assets"))
        self.scenes = []
        for name in EXAMPLE_SCENES:
            self.scenes.append(shutil.copy(os.path.join(SOURCE_DIR, "scenes", "examples", name), scenes))
        drop = os.path.join(scenes, "filmed_drop.yaml")
        with open(drop, "w") as f:
            f.write(FILMED_DROP)
        self.scenes.append(drop)
        # the processes run in an empty folder (nothing may land there) and keep their shader cache here, so
        # that the temporaries a kill leaves in the cache stay out of the user's
        self.cwd = os.path.join(self.root, "cwd")
        os.makedirs(self.cwd)
        self.env = dict(os.environ, XDG_CACHE_HOME=os.path.join(self.root, "cache"))

    def args(self, out, *extra, jobs=JOBS):
        return [self.exe, "run", *self.scenes, "--out", out, "-j", jobs, *extra]

    def run(self, out, *extra, jobs=JOBS):
        return subprocess.run(self.args(out, *extra, jobs=jobs), cwd=self.cwd, env=self.env,
                              capture_output=True, text=True, timeout=300)

    def start(self, out, *extra):
        return subprocess.Popen(self.args(out, *extra), cwd=self.cwd, env=self.env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)


def tree(folder):
    """(directories, {relative path: bytes}) of every regular file under folder; no other kind of entry."""
    dirs, files = set(), {}
    if not os.path.exists(folder):
        return dirs, files
    for at, subdirs, names in os.walk(folder):
        for d in subdirs:
            path = os.path.join(at, d)
            assert not os.path.islink(path), f"{path}: a symbolic link"
            dirs.add(os.path.relpath(path, folder))
        # a run's staging folder (SCENE/.run.tmp.XXXXXX) is a temporary: listed, its contents not read
        subdirs[:] = [d for d in subdirs if not TEMPORARY.match(d)]
        for name in names:
            path = os.path.join(at, name)
            assert os.path.isfile(path) and not os.path.islink(path), f"{path}: not a regular file"
            with open(path, "rb") as f:
                files[os.path.relpath(path, folder)] = f.read()
    return dirs, files


def describe(data):
    return f"{len(data)} bytes"


def assert_only_complete_files(out, clean, note):
    """After a kill: every file under out is the clean run's file of that path, or a temporary of one; a scene
    folder with a summary holds all of the clean run's files."""
    clean_dirs, clean_files = clean
    dirs, files = tree(out)
    dirs = {d for d in dirs if not TEMPORARY.match(os.path.basename(d))}  # staging folders a kill left
    assert dirs <= clean_dirs, f"{note}: folders the clean run has not: {sorted(dirs - clean_dirs)}"
    for rel, data in sorted(files.items()):
        m = TEMPORARY.match(os.path.basename(rel))
        if m:
            target = os.path.join(os.path.dirname(rel), m.group(1))
            assert target in clean_files, f"{note}: {rel}: a temporary of a file the clean run does not write"
            continue
        assert rel in clean_files, f"{note}: {rel}: a file the clean run does not write"
        assert data == clean_files[rel], (
            f"{note}: {rel}: {describe(data)}, the clean run's {describe(clean_files[rel])}, "
            f"{'a prefix of it (truncated)' if clean_files[rel].startswith(data) else 'different bytes'}")
    for scene in dirs:
        if os.path.join(scene, "summary.json") in files:
            missing = sorted(rel for rel in clean_files if rel.startswith(scene + os.sep) and rel not in files)
            assert not missing, f"{note}: {scene} has its summary but lacks {missing}"


def assert_same_tree(out, clean, note):
    """After a run that finished: the clean run's folders and files, byte for byte, and nothing else."""
    clean_dirs, clean_files = clean
    dirs, files = tree(out)
    missing, extra = sorted(set(clean_files) - set(files)), sorted(set(files) - set(clean_files))
    assert missing == [], f"{note}: missing files: {missing}"
    assert extra == [], f"{note}: files the clean run has not: {extra}"
    assert dirs == clean_dirs, f"{note}: folders differ: {sorted(dirs ^ clean_dirs)}"
    differing = [f"{rel} ({describe(files[rel])}, the clean run's {describe(clean_files[rel])})"
                 for rel in sorted(files) if files[rel] != clean_files[rel]]
    assert differing == [], f"{note}: files whose bytes differ from the clean run's: {differing}"


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    b = Batch(tmp_path_factory.mktemp("kill_resume"))
    # the first run, -j 1, also fills the shader cache; the second, the clean run the others are compared with,
    # gives the duration the kill moments are drawn across
    b.first_dir = os.path.join(b.root, "out_first")
    r = b.run(b.first_dir, jobs="1")
    assert r.returncode == 0, r.stdout + r.stderr
    b.clean_dir = os.path.join(b.root, "out_clean")
    t0 = time.monotonic()
    r = b.run(b.clean_dir)
    b.duration = time.monotonic() - t0
    assert r.returncode == 0, r.stdout + r.stderr
    b.clean = tree(b.clean_dir)
    kinds = {os.path.splitext(rel)[1] for rel in b.clean[1]}
    assert {".csv", ".jsonl", ".json", ".png", ".mp4"} <= kinds, kinds
    return b


def test_two_clean_runs_into_different_folders_with_different_jobs_write_the_same_bytes(batch):
    assert_same_tree(batch.first_dir, batch.clean, "the first run (-j 1), against the clean run (-j 2)")


def test_a_scene_rerun_in_a_process_whose_heap_held_other_bytes_writes_the_same_files(batch):
    # A resumed run reruns a scene in a process whose memory went through other scenes than in the clean run.
    # Its files must not depend on what freshly allocated memory held: glibc's MALLOC_PERTURB_ fills it with
    # another byte, so a file that differs here was made from memory nothing had written. (With libx264 0.164,
    # the H.264 encoder image/video.cpp uses, the video differs so: the veryfast preset's mb-tree rate control
    # depends on such memory; encoded with mbtree=0 it does not.)
    drop = batch.scenes[-1]
    out = os.path.join(batch.root, "out_perturbed")
    env = dict(batch.env, MALLOC_PERTURB_="1")
    r = subprocess.run([batch.exe, "run", drop, "--out", out, "-j", "1"], cwd=batch.cwd, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    scene = "filmed_drop"
    _, files = batch.clean
    clean_scene = ({scene}, {rel: data for rel, data in files.items() if rel.startswith(scene + os.sep)})
    assert_same_tree(out, clean_scene, "filmed_drop run alone with MALLOC_PERTURB_=1")


def test_the_checks_reject_a_truncated_a_changed_a_missing_and_a_foreign_file(batch):
    _, clean_files = batch.clean
    poses = next(rel for rel in sorted(clean_files) if rel.endswith("poses.csv"))
    summary = os.path.join(os.path.dirname(poses), "summary.json")
    image = next(rel for rel in sorted(clean_files) if rel.endswith(".png"))

    def copy(name):
        out = os.path.join(batch.root, name)
        shutil.rmtree(out, ignore_errors=True)
        shutil.copytree(batch.clean_dir, out)
        return out

    # a log cut short, as a write that was not atomic would leave it
    out = copy("check_truncated")
    with open(os.path.join(out, poses), "r+b") as f:
        f.truncate(len(clean_files[poses]) // 2)
    with pytest.raises(AssertionError, match="truncated"):
        assert_only_complete_files(out, batch.clean, "truncated")
    with pytest.raises(AssertionError):
        assert_same_tree(out, batch.clean, "truncated")

    # an image of the same size with one byte changed
    out = copy("check_changed")
    with open(os.path.join(out, image), "r+b") as f:
        f.seek(len(clean_files[image]) // 2)
        byte = f.read(1)
        f.seek(-1, os.SEEK_CUR)
        f.write(bytes([byte[0] ^ 0xFF]))
    with pytest.raises(AssertionError, match="different bytes"):
        assert_only_complete_files(out, batch.clean, "changed")

    # a scene folder with its summary but not its log: incomplete though every file present is right
    out = copy("check_missing")
    os.remove(os.path.join(out, poses))
    with pytest.raises(AssertionError, match="has its summary but lacks"):
        assert_only_complete_files(out, batch.clean, "missing")
    with pytest.raises(AssertionError):
        assert_same_tree(out, batch.clean, "missing")
    os.remove(os.path.join(out, summary))
    assert_only_complete_files(out, batch.clean, "missing, without its summary")  # an unfinished scene: fine

    # a file the clean run does not write, and a leftover temporary after a run that finished
    out = copy("check_foreign")
    with open(os.path.join(out, os.path.dirname(poses), "notes.txt"), "w") as f:
        f.write("x")
    with pytest.raises(AssertionError, match="does not write"):
        assert_only_complete_files(out, batch.clean, "foreign")
    os.remove(os.path.join(out, os.path.dirname(poses), "notes.txt"))
    with open(os.path.join(out, poses + ".tmp.Ab12Cd"), "w") as f:
        f.write("x")
    assert_only_complete_files(out, batch.clean, "a temporary after a kill")
    with pytest.raises(AssertionError):
        assert_same_tree(out, batch.clean, "a temporary after a finished run")


def finished_scenes(out):
    """The scene folders under out that hold a summary."""
    if not os.path.isdir(out):
        return 0
    return sum(os.path.isfile(os.path.join(out, d, "summary.json")) for d in os.listdir(out))


def test_a_batch_killed_at_random_moments_leaves_only_complete_files_and_resumes_to_the_clean_bytes(batch):
    rng = random.Random(SEED)
    kills = attempts = 0
    resumed_after_consecutive_kills = 0
    history = []  # what each run did, for the failure messages
    problems = []  # every check that failed: the batch goes on, so that one failure does not hide the others

    def check(what, *args):
        try:
            what(*args)
        except AssertionError as e:
            problems.append(str(e).split("\nassert ")[0])

    rounds = list(KILL_ROUNDS)
    round_no = 0
    while rounds and attempts < MAX_ATTEMPTS:
        wanted = rounds.pop(0)
        out = os.path.join(batch.root, f"out_k{round_no}")
        killed_in_a_row = 0
        finished = False  # a resumed run of the round went to the end before its kill came
        while killed_in_a_row < wanted and attempts < MAX_ATTEMPTS:
            attempts += 1
            # the first run of a round starts afresh, its kill anywhere in the clean run's duration; the next
            # ones are the task requeued, which resumes: their kill comes within the share of the duration the
            # unfinished scenes take, roughly
            requeued = killed_in_a_row > 0
            left = 1 - finished_scenes(out) / len(batch.scenes) if requeued else 1
            delay = rng.uniform(0, batch.duration * left)
            proc = batch.start(out, *(["--resume"] if requeued else []))
            time.sleep(delay)
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            rc = proc.wait(timeout=300)
            note = (f"seed {SEED}, round {round_no}, attempt {attempts}: {'a resumed' if requeued else 'a'} run "
                    f"killed at {delay:.3f} s (the clean batch takes {batch.duration:.3f} s)")
            history.append(f"{note}: exit {rc}")
            if rc == -signal.SIGKILL:
                kills += 1
                killed_in_a_row += 1
                check(assert_only_complete_files, out, batch.clean, note)
                continue
            # done before the kill came: then it finished the batch
            assert rc == 0, f"{note}: exit {rc}"
            check(assert_same_tree, out, batch.clean, f"{note}, which had finished")
            if requeued:
                finished = True
                break
            # the round's first run finished: the next one runs the batch again into the finished folder
        if killed_in_a_row > 0 and not finished:
            r = batch.run(out, "--resume")
            note = f"seed {SEED}, round {round_no}: --resume after {killed_in_a_row} kill(s) in a row"
            history.append(f"{note}: exit {r.returncode}")
            assert r.returncode == 0, f"{note}: exit {r.returncode}\n{r.stdout}{r.stderr}"
            check(assert_same_tree, out, batch.clean, note)
        if killed_in_a_row > 1:
            resumed_after_consecutive_kills += 1
        if killed_in_a_row < wanted:
            rounds.append(wanted)  # a resumed run finished too soon: that round again, in a folder of its own
        round_no += 1

    if rounds:
        problems.append(f"{MAX_ATTEMPTS} runs, and the kills of {rounds} still to come:\n" + "\n".join(history))
    else:
        # a resume of a finished batch skips every scene and changes nothing
        r = batch.run(out, "--resume")
        assert r.returncode == 0, r.stdout + r.stderr
        assert f"0 failed, 0 could not run, {len(batch.scenes)} already complete" in r.stdout + r.stderr, r.stdout
        check(assert_same_tree, out, batch.clean, "a resume of a finished batch")

    assert not problems, f"{len(problems)} of the checks failed:\n" + "\n".join(problems)
    assert kills >= MIN_KILLS, f"only {kills} kills landed mid-run:\n" + "\n".join(history)
    assert resumed_after_consecutive_kills >= 1, "no resume after consecutive kills:\n" + "\n".join(history)
    assert os.listdir(batch.cwd) == [], "files in the working folder"
