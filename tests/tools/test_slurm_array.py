"""The job array of docs/cli.md ("A batch on a cluster") on a real single-node Slurm cluster.

The module starts munged, slurmctld and slurmd on localhost from Debian's slurm-wlm and munge, every file of
theirs (slurm.conf, key, sockets, state, spool, pid files and logs) in one temporary folder, submits the
documented script over a batch of the repository's scenes and one slower scene with `--shard`, requeues the
task of the slower scene while that scene runs, waits for the array, and stops every daemon it started, also
when something fails. The tests then compare what the array wrote with a local run of the same batch.

Skipped only where Slurm or munge is not installed (tools/install_deps.sh --tests installs both).
"""

import os
import re
import shlex
import shutil
import signal
import socket
import stat
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")
SOURCE = Path(os.environ.get("ROBOSANDBOX_SOURCE_DIR") or Path(__file__).resolve().parents[2])

TASKS = 4                   # the array's size: --array=1-4, so --shard K/4
SLOW_SCENE = "zz_long_hold"  # named to come last in the glob, so that its shard's other scenes run before it
CLUSTER_UP_S = 60           # munged, slurmctld and slurmd up and the node idle
ARRAY_DONE_S = 150          # the whole array, the requeued task included
COMMAND_S = 20              # any one client command (sbatch, scontrol, sinfo)
BUDGET_S = 200              # every wait of the module together: a hang fails within this, with the daemons' logs

# About 1.4 million steps of the toy arm without images: a few seconds, long enough to requeue its task
# while it runs. It passes like the others, so that its shard's exit code is 0.
SLOW_SCENE_YAML = f"""\
# a long hold after a short trajectory, logged every 10 s of simulated time
name: {SLOW_SCENE}
robot:
  urdf: toy_arm
world:
  gravity: [0, 0, -9.81]
  timestep: 1/240
cases:
  - name: hold
    trajectory:
      interpolation: cubic
      waypoints:
        - {{time: 0.0, q: [0, 0, 0]}}
        - {{time: 1.5, q: [0.5pi, pi/3, 0.5]}}
        - {{time: 3.0, q: [pi, -pi/3, -0.5]}}
    duration: 6000.0
    log_every: 2400
    tolerance: 1e-6
output:
  links: [link1, link2, link3, end_effector]
  joint_states: true
  analytic: true
  images: false
"""

DAEMONS = ("munged", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "scontrol", "sinfo", "scancel")


def documented_job_script():
    """The sh block under "A batch on a cluster" in docs/cli.md, as written there."""
    text = (SOURCE / "docs" / "cli.md").read_text()
    at = text.find("**A batch on a cluster.**")
    assert at >= 0, "docs/cli.md has no 'A batch on a cluster' paragraph"
    block = re.search(r"```sh\n(.*?)```", text[at:], re.S)
    assert block, "docs/cli.md: no sh block after 'A batch on a cluster'"
    return block.group(1)


def adapted_job_script(cli):
    """The documented script with only its paths and its array's size changed for this machine."""
    script = documented_job_script()
    changes = [
        (r"^#SBATCH --array=1-\d+$", f"#SBATCH --array=1-{TASKS}"),
        (r"^#SBATCH --cpus-per-task=\d+$", "#SBATCH --cpus-per-task=1"),
        (r"\./build/tools/robosandbox ", shlex.quote(cli) + " "),
    ]
    for pattern, replacement in changes:
        script, n = re.subn(pattern, replacement, script, flags=re.M)
        assert n == 1, f"docs/cli.md's job-array script has changed: no single match for {pattern!r}:\n{script}"
    for needed in ("scenes/batch/*.yaml", "--out results", '--shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"',
                   "--resume", '-j "$SLURM_CPUS_PER_TASK"'):
        assert needed in script, f"docs/cli.md's job-array script no longer has {needed}:\n{script}"
    return script


def free_ports(n):
    """n TCP ports that nothing listens on now (bound, then released)."""
    socks = []
    try:
        for _ in range(n):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.bind(("127.0.0.1", 0))
            socks.append(s)
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def tail(path, lines=60):
    try:
        return "\n".join(Path(path).read_text(errors="replace").splitlines()[-lines:])
    except OSError as e:
        return f"({e})"


class Cluster:
    """munged, slurmctld and slurmd on localhost, everything under `root`."""

    def __init__(self, root):
        self.root = Path(root)
        self.procs = {}          # name -> Popen
        self.deadline = time.monotonic() + BUDGET_S
        self.marker = f"ROBOSANDBOX_SLURM_TEST={self.root}"
        self.conf = self.root / "etc" / "slurm.conf"
        self.munge_socket = self.root / "socket" / "munge.socket"
        self.env = dict(os.environ)
        self.env["SLURM_CONF"] = str(self.conf)
        self.env["ROBOSANDBOX_SLURM_TEST"] = str(self.root)   # every process of ours carries it, see stop()
        for var in [v for v in self.env if v.startswith(("SLURM_", "SBATCH_", "SQUEUE_", "SINFO_"))]:
            if var != "SLURM_CONF":
                del self.env[var]

    # --- what to show when something goes wrong
    def logs(self):
        parts = [f"--- the cluster's folder: {self.root}"]
        for name in ("slurmctld.log", "slurmd.log", "munged.stdout", "slurmctld.stdout", "slurmd.stdout"):
            parts.append(f"--- {name} (last lines)\n{tail(self.root / 'log' / name)}")
        for name, p in self.procs.items():
            parts.append(f"--- {name}: pid {p.pid}, exit {p.poll()}")
        return "\n".join(parts)

    def run(self, *args, timeout=COMMAND_S, check=True, cwd=None):
        try:
            out = subprocess.run(args, env=self.env, cwd=cwd, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{' '.join(args)} hung for {timeout} s\n{self.logs()}")
        if check and out.returncode != 0:
            pytest.fail(f"{' '.join(args)} exited {out.returncode}: {out.stderr.strip()}\n{self.logs()}")
        return out

    def wait_for(self, what, predicate, timeout):
        deadline = min(time.monotonic() + timeout, self.deadline)
        while time.monotonic() < deadline:
            for name, p in self.procs.items():
                if p.poll() is not None:
                    pytest.fail(f"{name} exited ({p.returncode}) while waiting for {what}\n{self.logs()}")
            value = predicate()
            if value:
                return value
            time.sleep(0.1)
        pytest.fail(f"timed out waiting for {what}\n{self.logs()}")

    def spawn(self, name, *args):
        log = open(self.root / "log" / f"{name}.stdout", "wb")
        self.procs[name] = subprocess.Popen(args, env=self.env, stdin=subprocess.DEVNULL, stdout=log,
                                            stderr=subprocess.STDOUT, start_new_session=True)
        log.close()

    # --- start
    def start(self):
        for d in ("etc", "munge", "log", "state", "spool", "run"):
            (self.root / d).mkdir(mode=0o700)
        # munged wants its socket's folder, and every folder above it, searchable by all; its key private
        (self.root / "socket").mkdir(mode=0o755)
        self.start_munge()
        self.write_conf()
        self.spawn("slurmctld", shutil.which("slurmctld"), "-D", "-i", "-f", str(self.conf))
        self.spawn("slurmd", shutil.which("slurmd"), "-D", "-f", str(self.conf), "-N", self.node)
        self.wait_for("the node to be idle in sinfo", self.node_idle, CLUSTER_UP_S)

    def start_munge(self):
        key = self.root / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(stat.S_IRUSR | stat.S_IWUSR)
        self.spawn("munged", shutil.which("munged"), "--foreground", f"--socket={self.munge_socket}",
                   f"--key-file={key}", f"--pid-file={self.root / 'run' / 'munged.pid'}",
                   f"--log-file={self.root / 'log' / 'munged.log'}",
                   f"--seed-file={self.root / 'munge' / 'munged.seed'}")
        self.wait_for("munged's socket", self.munge_socket.exists, CLUSTER_UP_S)

    def write_conf(self):
        hw = subprocess.run([shutil.which("slurmd"), "-C"], env=self.env, capture_output=True, text=True,
                            timeout=COMMAND_S)
        line = next((l for l in hw.stdout.splitlines() if l.startswith("NodeName=")), None)
        assert line, f"slurmd -C printed no NodeName line: {hw.stdout} {hw.stderr}"
        fields = dict(f.split("=", 1) for f in line.split())
        self.node = socket.gethostname().split(".")[0]
        node_hw = " ".join(f"{k}={fields[k]}" for k in ("CPUs", "Boards", "SocketsPerBoard", "CoresPerSocket",
                                                        "ThreadsPerCore", "RealMemory") if k in fields)
        ctld_port, slurmd_port = free_ports(2)
        r = self.root
        self.conf.write_text(f"""\
ClusterName=robosandbox-test
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.munge_socket}
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/run/slurmctld.pid
SlurmdPidFile={r}/run/slurmd.pid
SlurmctldLogFile={r}/log/slurmctld.log
SlurmdLogFile={r}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
KillWait=5
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
NodeName={self.node} NodeAddr=127.0.0.1 {node_hw} State=UNKNOWN
PartitionName=batch Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
""")

    def node_idle(self):
        out = self.run("sinfo", "-h", "-N", "-o", "%N %t", check=False, timeout=5)
        return out.returncode == 0 and f"{self.node} idle" in out.stdout

    # --- jobs
    def tasks(self, job_id):
        """{task id: {field: value}} from `scontrol -o show job`, one line per array task."""
        out = self.run("scontrol", "-o", "show", "job", job_id, check=False)
        tasks = {}
        for line in out.stdout.splitlines():
            fields = dict(re.findall(r"(\w+)=(\S*)", line))
            if fields.get("ArrayJobId") == job_id and fields.get("ArrayTaskId", "").isdigit():
                tasks[int(fields["ArrayTaskId"])] = fields
        return tasks

    # --- stop: every process we started, and whatever they started (slurmstepd, the job's shells)
    def ours(self):
        """Pids of live processes whose environment carries this cluster's marker, ourselves left out."""
        pids = []
        needle = b"\0" + self.marker.encode() + b"\0"
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) == os.getpid():
                continue
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    if needle in b"\0" + f.read() + b"\0":
                        pids.append(int(entry))
            except OSError:
                pass
        return pids

    def stop(self):
        """Stops the jobs and the daemons, then kills whatever of ours is left; returns the pids that survived."""
        if "slurmctld" in self.procs and self.procs["slurmctld"].poll() is None:
            try:
                subprocess.run(["scancel", "--full", "--user=root"], env=self.env, capture_output=True, timeout=10,
                               check=False)
            except subprocess.TimeoutExpired:
                pass
        for name in ("slurmd", "slurmctld", "munged"):
            p = self.procs.get(name)
            if p is None or p.poll() is not None:
                continue
            p.send_signal(signal.SIGTERM)
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    pass
        # slurmstepd and the jobs' processes, and anything a daemon left: all carry the marker
        for _ in range(10):
            pids = self.ours()
            if not pids:
                break
            for pid in pids:
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
            time.sleep(0.2)
        return self.ours()


@pytest.fixture(scope="module")
def array_run():
    missing = [t for t in DAEMONS + CLIENTS if shutil.which(t) is None]
    if missing:
        pytest.skip(f"Slurm or munge is not installed (no {', '.join(missing)}): "
                    "apt-get install slurm-wlm munge, as tools/install_deps.sh --tests does")
    assert CLI and os.access(CLI, os.X_OK), f"ROBOSANDBOX_CLI is not an executable: {CLI!r}"

    root = Path(tempfile.mkdtemp(prefix="rs-slurm-"))   # short: munged's socket path must fit in sun_path
    os.chmod(root, 0o711)
    work = root / "work"
    batch = work / "scenes" / "batch"
    batch.mkdir(parents=True)
    # the repository's example scenes name their robots as ../../assets/..., relative to scenes/examples/
    (work / "assets").symlink_to(SOURCE / "assets")
    for scene in sorted((SOURCE / "scenes" / "examples").glob("*.yaml")):
        shutil.copy(scene, batch / scene.name)
    (batch / f"{SLOW_SCENE}.yaml").write_text(SLOW_SCENE_YAML)
    script = work / "array.sh"
    script.write_text(adapted_job_script(CLI))

    cluster = Cluster(root)
    result = {"work": work, "batch": batch}
    try:
        cluster.start()
        job_id = cluster.run("sbatch", "--parsable", str(script), cwd=work).stdout.strip().split(";")[0]
        assert job_id.isdigit(), f"sbatch --parsable printed {job_id!r}"
        result["job_id"] = job_id

        # The task to requeue is the one running the slow scene, found by the lock `run` holds on the scene's
        # folder while it runs; with -j 1 and the slow scene last in the glob, its shard's other scenes are done.
        def task_running_the_slow_scene():
            folder = work / "results" / SLOW_SCENE
            assert not (folder / "summary.json").exists(), \
                f"{SLOW_SCENE} finished before its task could be requeued: make it longer"
            return folder.is_dir() and locking_task(folder, job_id)

        requeued, first_run = cluster.wait_for(f"a task to start {SLOW_SCENE}", task_running_the_slow_scene,
                                               ARRAY_DONE_S)
        cluster.run("scontrol", "requeue", f"{job_id}_{requeued}")
        result["requeued"] = requeued
        result["slow_scene_done_at_requeue"] = (work / "results" / SLOW_SCENE / "summary.json").exists()

        def requeued_task_back_in_the_queue():
            task = cluster.tasks(job_id).get(requeued)
            back = task and task["Restarts"] != "0" and task["JobState"] in ("PENDING", "RUNNING", "COMPLETED")
            return task if back else None

        result["after_requeue"] = cluster.wait_for(f"task {requeued} to be killed and queued again",
                                                   requeued_task_back_in_the_queue, COMMAND_S)
        # Slurm holds a requeued job back for about two minutes (its BeginTime); let it start sooner, but only
        # once the killed run has exited (the task can be pending again while that process still ends) and in a
        # later second than the one in which slurmd revoked the job's credential: a credential of that second is
        # refused too ("Job credential revoked") and the task would fail instead of running again
        cluster.wait_for(f"the killed run (pid {first_run}) to exit", lambda: has_exited(first_run), COMMAND_S)
        time.sleep(2)
        if result["after_requeue"]["JobState"] == "PENDING":
            cluster.run("scontrol", "update", f"JobId={job_id}_{requeued}", "StartTime=now")

        def array_finished():
            tasks = cluster.tasks(job_id)
            done = len(tasks) == TASKS and all(t["JobState"] in ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT",
                                                                   "NODE_FAIL", "OUT_OF_MEMORY")
                                               for t in tasks.values())
            return tasks if done else None

        result["tasks"] = cluster.wait_for("the array to finish", array_finished, ARRAY_DONE_S)
        result["logs"] = {k: tail(work / f"slurm-{job_id}_{k}.out", 200) for k in range(1, TASKS + 1)}
        result["daemon_logs"] = cluster.logs()
    finally:
        leftover = cluster.stop()
    assert not leftover, f"processes of the test cluster still alive after teardown: {leftover}"

    # the same batch, the same files, on this machine without Slurm
    local = subprocess.run([CLI, "run", *sorted(str(p.relative_to(work)) for p in batch.glob("*.yaml")),
                            "--out", "local"], cwd=work, capture_output=True, text=True, timeout=ARRAY_DONE_S)
    assert local.returncode == 0, f"the local run failed ({local.returncode}): {local.stderr}"
    yield result
    shutil.rmtree(root, ignore_errors=True)


def locking_task(folder, job_id):
    """(array task, pid) of the process of `job_id` that holds a flock on `folder`, or None."""
    st = os.stat(folder)
    key = f"{os.major(st.st_dev):02x}:{os.minor(st.st_dev):02x}:{st.st_ino}"
    with open("/proc/locks") as f:
        holders = [int(m.group(1)) for m in re.finditer(r"^\d+: FLOCK\s+\S+\s+\S+\s+(\d+)\s+(\S+)", f.read(), re.M)
                   if m.group(2) == key]
    for pid in holders:
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if b"=" in v)
        except OSError:
            continue
        if env.get(b"SLURM_ARRAY_JOB_ID") == job_id.encode() and env.get(b"SLURM_ARRAY_TASK_ID", b"").isdigit():
            return int(env[b"SLURM_ARRAY_TASK_ID"]), pid
    return None


def has_exited(pid):
    """Whether the process is gone or a zombie (which holds no locks any more)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] in ("Z", "X")
    except OSError:
        return True


def files_under(folder):
    return {str(p.relative_to(folder)): p for p in sorted(Path(folder).rglob("*")) if p.is_file()}


def test_every_array_task_completes_with_exit_code_zero(array_run):
    tasks = array_run["tasks"]
    assert sorted(tasks) == list(range(1, TASKS + 1))
    for k, t in tasks.items():
        assert (t["JobState"], t["ExitCode"]) == ("COMPLETED", "0:0"), \
            f"task {k}: {t['JobState']} {t['ExitCode']}\n{array_run['logs'][k]}\n{array_run['daemon_logs']}"


def test_the_requeued_task_restarted_while_its_slow_scene_ran(array_run):
    k = array_run["requeued"]
    assert not array_run["slow_scene_done_at_requeue"]
    assert array_run["after_requeue"]["Restarts"] == "1", array_run["after_requeue"]
    assert array_run["tasks"][k]["Restarts"] == "1", array_run["tasks"][k]
    others = {j: t["Restarts"] for j, t in array_run["tasks"].items() if j != k}
    assert set(others.values()) == {"0"}, others


def test_the_requeued_task_skips_the_scenes_it_had_passed_and_reruns_the_interrupted_one(array_run):
    k = array_run["requeued"]
    log = array_run["logs"][k]
    verdicts = re.findall(r"^(PASS|FAIL): (\d+) of (\d+) scenes passed, (\d+) failed, (\d+) could not run, "
                          r"(\d+) already complete$", log, re.M)
    assert verdicts, f"task {k}'s log has no verdict line:\n{log}"
    status, passed, total, failed, errors, skipped = verdicts[-1]
    total = int(total)
    # the slow scene's shard holds other scenes too (its name is chosen so), all run before it
    assert total >= 2, f"task {k} ran only {total} scene(s); rename {SLOW_SCENE} into a fuller shard\n{log}"
    assert (status, int(passed), int(failed), int(errors), int(skipped)) == ("PASS", total, 0, 0, total - 1), log
    assert re.search(rf"^\[\d+/\d+\] {SLOW_SCENE}: PASS", log, re.M), log


def test_the_shards_split_the_batch_without_overlap(array_run):
    ran = {}
    for k, log in array_run["logs"].items():
        # a task's scenes as its log names them: "[i/n] NAME: ..." for several, "wrote results/NAME/..." for one
        names = set(re.findall(r"^\[\d+/\d+\] (\S+): ", log, re.M))
        names |= set(re.findall(r"\bresults/([^/\s]+)/summary\.json", log))
        for name in names:
            ran.setdefault(name, []).append(k)
    expected = sorted(p.stem for p in array_run["batch"].glob("*.yaml"))
    assert sorted(ran) == expected, ran
    assert all(len(tasks) == 1 for tasks in ran.values()), ran
    assert len({k for tasks in ran.values() for k in tasks}) > 1, f"one task ran every scene: {ran}"


def test_the_union_of_the_arrays_outputs_equals_a_local_run_byte_for_byte(array_run):
    # Two local runs of these scenes are byte-identical (summaries hold no timings), so nothing is left out.
    array = files_under(array_run["work"] / "results")
    local = files_under(array_run["work"] / "local")
    assert local, "the local run wrote nothing"
    assert sorted(array) == sorted(local), \
        f"only in the array: {sorted(set(array) - set(local))}; only local: {sorted(set(local) - set(array))}"
    differ = [name for name in local if array[name].read_bytes() != local[name].read_bytes()]
    assert not differ, f"files that differ between the array and the local run: {differ}"
