"""Processes for the ROS tests: each child in its own process group and killed with
this process (PR_SET_PDEATHSIG) even when the test itself is killed, a master on a
free port, and a check by environment that nothing started is left running."""
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

procs = []
dirs = []  # removed by finish()


def temp_dir(prefix):
    d = tempfile.mkdtemp(prefix=prefix)
    dirs.append(d)
    return d


def die_with_parent():
    os.setsid()
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def start(args, env, **kw):
    p = subprocess.Popen(args, env=env, preexec_fn=die_with_parent, **kw)
    procs.append(p)
    return p


def stop_all():
    for p in reversed(procs):
        if p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGINT)
                p.wait(timeout=10)
            except (subprocess.TimeoutExpired, ProcessLookupError):
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                p.wait()


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def left_behind():
    """Processes other than this one whose environment names our master: ours, still running."""
    key = f"ROS_MASTER_URI={os.environ.get('ROS_MASTER_URI', '-')}".encode()
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        if int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                if key in f.read().split(b"\0"):
                    out.append(int(pid))
        except OSError:
            pass
    return [p.pid for p in procs if p.poll() is None] + out


def start_master():
    """rosmaster on a free port; this process's environment points at it. Returns the env."""
    import rosgraph
    tmp = temp_dir("ros-test-")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOSTNAME="127.0.0.1", ROS_HOME=tmp,
               ROS_LOG_DIR=tmp)
    os.environ.update(env)
    start(["rosmaster", "--core", "-p", str(port)], env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    master = rosgraph.Master("/gaplan_test", master_uri=env["ROS_MASTER_URI"])
    for _ in range(100):
        try:
            master.getPid()
            return env, master, tmp
        except Exception:
            time.sleep(0.1)
    raise AssertionError("rosmaster did not come up")


def finish(status):
    """Stops everything, then fails the test if anything is left: the exit status."""
    try:
        import rospy
        rospy.signal_shutdown("done")
    except Exception:
        pass
    stop_all()
    time.sleep(0.2)
    left = left_behind()
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)
    if left:
        print("FAIL: processes left running:", left)
        return 1
    print("ok: nothing left running")
    return status


def run_test(main):
    """Runs a test's main: an AssertionError is a FAIL line; always finish() (exit status)."""
    import sys
    status = 0
    try:
        main()
    except AssertionError as e:
        print("FAIL:", e)
        status = 1
    sys.exit(finish(status))
