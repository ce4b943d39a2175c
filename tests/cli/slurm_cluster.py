"""A real single-node Slurm cluster for tests, started in a temporary folder and stopped again.

    with SingleNodeSlurm(work_dir) as slurm:
        slurm.run(["srun", "-n", "2", "hostname"])
        job = slurm.sbatch(["--array=0-3", "script.sh"])
        slurm.wait([job])

munged runs as user munge on its own socket and key; slurmctld and slurmd (SlurmUser=root) use
a generated slurm.conf (DESIGN.md section 10) on ports of their own, so a system Slurm or munge
is left alone. On exit it stops exactly the daemons it started, by the pids in their pid files.
Needs root and Debian's slurm-wlm and munge (./run.sh installs them).
"""

import os
import shutil
import signal
import socket
import subprocess
import time

DAEMONS = ("slurmctld", "slurmd", "munged")


def available():
    """Why this machine cannot start the cluster, or None."""
    if os.geteuid() != 0:
        return "needs root (munged runs as user munge, slurmd as root)"
    for tool in ("munged", "mungekey", "slurmctld", "slurmd", "srun", "sbatch", "squeue", "sacct"):
        if shutil.which(tool) is None and not os.path.exists("/usr/sbin/" + tool):
            return tool + " is missing (Debian packages slurm-wlm and munge)"
    return None


def free_port():
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


class SingleNodeSlurm:
    def __init__(self, work_dir, cpus=None):
        self.dir = os.path.abspath(work_dir)
        self.host = socket.gethostname().split(".")[0]
        self.cpus = cpus or os.cpu_count()
        self.conf = os.path.join(self.dir, "slurm.conf")
        self.pids = {}
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        for name in list(self.env):
            if name.startswith("SLURM_") and name != "SLURM_CONF":
                del self.env[name]  # a test run inside a Slurm job must not leak its job's variables

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def __enter__(self):
        shutil.rmtree(self.dir, ignore_errors=True)
        for sub in ("state", "spool", "log", "jobs"):
            os.makedirs(self.path(sub))
        os.chmod(self.dir, 0o755)
        try:
            self._start_munge()
            self._write_conf()
            for daemon in ("slurmctld", "slurmd"):
                subprocess.run([shutil.which(daemon) or "/usr/sbin/" + daemon], env=self.env, check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                self.pids[daemon] = self._read_pid(self.path(daemon + ".pid"), daemon)
            self._wait_idle()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc):
        self.stop()
        return False

    def _start_munge(self):
        munge = self.path("munge")
        os.makedirs(munge)
        shutil.chown(munge, "munge", "munge")
        os.chmod(munge, 0o755)  # the socket's folder must be searchable by every user
        key = os.path.join(munge, "munge.key")
        subprocess.run(["runuser", "-u", "munge", "--", "mungekey", "-c", "-k", key], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        subprocess.run(["runuser", "-u", "munge", "--", "munged", "--key-file=" + key,
                        "--socket=" + os.path.join(munge, "munge.socket"),
                        "--pid-file=" + os.path.join(munge, "munged.pid"),
                        "--log-file=" + os.path.join(munge, "munged.log"),
                        "--seed-file=" + os.path.join(munge, "munged.seed")], check=True)
        self.pids["munged"] = self._read_pid(os.path.join(munge, "munged.pid"), "munged")

    def _write_conf(self):
        lines = [
            "ClusterName=mjnavtest",
            "SlurmctldHost=" + self.host,
            "SlurmUser=root",
            "SlurmctldPort=%d" % free_port(),
            "SlurmdPort=%d" % free_port(),
            "AuthType=auth/munge",
            "AuthInfo=socket=" + self.path("munge", "munge.socket"),
            "CredType=cred/munge",
            "StateSaveLocation=" + self.path("state"),
            "SlurmdSpoolDir=" + self.path("spool"),
            "SlurmctldPidFile=" + self.path("slurmctld.pid"),
            "SlurmdPidFile=" + self.path("slurmd.pid"),
            "SlurmctldLogFile=" + self.path("log", "slurmctld.log"),
            "SlurmdLogFile=" + self.path("log", "slurmd.log"),
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "ReturnToService=2",
            "MpiDefault=none",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            # Finished jobs stay listed for a while, so wait() can read their exit codes.
            "MinJobAge=600",
            "SchedulerParameters=defer_batch=0",
            "NodeName=%s CPUs=%d State=UNKNOWN" % (self.host, self.cpus),
            "PartitionName=test Nodes=%s Default=YES MaxTime=INFINITE State=UP" % self.host,
        ]
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")

    @staticmethod
    def _read_pid(path, daemon, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            try:
                with open(path) as f:
                    return int(f.read().strip())
            except (OSError, ValueError):
                time.sleep(0.1)
        raise RuntimeError("%s did not write its pid file %s" % (daemon, path))

    def _wait_idle(self, timeout=60):
        deadline = time.time() + timeout
        while time.time() < deadline:
            out = subprocess.run(["sinfo", "-h", "-o", "%t"], env=self.env, capture_output=True, text=True)
            if out.returncode == 0 and out.stdout.strip() in ("idle", "mix", "alloc"):
                return
            time.sleep(0.5)
        raise RuntimeError("the node did not come up: " + self.log_tail())

    def log_tail(self, lines=15):
        text = []
        for name in ("slurmctld.log", "slurmd.log"):
            try:
                with open(self.path("log", name)) as f:
                    text.append(name + ":\n" + "".join(f.readlines()[-lines:]))
            except OSError:
                pass
        return "\n".join(text)

    def run(self, args, **kwargs):
        """A Slurm client command (srun, sbatch, ...) against this cluster."""
        kwargs.setdefault("env", self.env)
        return subprocess.run(args, **kwargs)

    def sbatch(self, args, cwd=None):
        """Submits a batch job; returns its job id."""
        out = self.run(["sbatch", "--parsable"] + args, capture_output=True, text=True, cwd=cwd)
        if out.returncode != 0:
            raise RuntimeError("sbatch %s failed: %s" % (" ".join(args), out.stderr))
        return out.stdout.strip().split(";")[0]

    def wait(self, jobs, timeout=600):
        """Waits until none of `jobs` (and their array tasks) is pending or running; returns
        {job or array task id: (state, exit code)} from scontrol."""
        deadline = time.time() + timeout
        while True:
            out = self.run(["squeue", "-h", "-o", "%i", "-j", ",".join(jobs)], capture_output=True, text=True)
            if out.returncode == 0 and not out.stdout.strip():
                break
            if time.time() > deadline:
                raise RuntimeError("jobs %s still queued after %d s:\n%s" % (jobs, timeout, out.stdout))
            time.sleep(0.5)
        states = {}
        for job in jobs:
            out = self.run(["scontrol", "-o", "show", "job", job], capture_output=True, text=True)
            for line in out.stdout.splitlines():
                fields = dict(f.split("=", 1) for f in line.split() if "=" in f)
                task = fields.get("ArrayTaskId")
                name = fields.get("ArrayJobId", fields.get("JobId")) + ("_" + task if task else "")
                states[name] = (fields.get("JobState"), fields.get("ExitCode"))
        return states

    def stop(self):
        """Stops the daemons this cluster started (by pid), slurmd and slurmctld first."""
        for daemon in DAEMONS:
            pid = self.pids.pop(daemon, None)
            if pid is None:
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            deadline = time.time() + 20
            while alive(pid) and time.time() < deadline:
                time.sleep(0.1)
            if alive(pid):
                os.kill(pid, signal.SIGKILL)


def alive(pid):
    """Whether `pid` runs (a zombie, left where nobody reaps the daemons, has ended)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False
