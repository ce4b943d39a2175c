#!/usr/bin/env python3
"""`cmake --install` (./run.sh install): the executable and the Python package land under the
prefix, and the installed package imports and reads a file with nothing from the build tree on
sys.path.

Usage: test_install.py BUILD_DIR WORK_DIR"""
import os
import shutil
import subprocess
import sys
import sysconfig

build, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
r = subprocess.run(["cmake", "--install", build, "--prefix", work], capture_output=True, text=True, timeout=300)
assert r.returncode == 0, r.stderr
version = f"python{sys.version_info.major}.{sys.version_info.minor}"
package = os.path.join(work, "lib", version, "dist-packages")
assert os.path.isfile(os.path.join(work, "bin", "mjnav")), os.listdir(work)
assert os.path.isfile(os.path.join(package, "mjnav", "__init__.py")), package
suffix = sysconfig.get_config_var("EXT_SUFFIX")
assert os.path.isfile(os.path.join(package, "mjnav", "_mjnav" + suffix)), os.listdir(os.path.join(package, "mjnav"))
# The default prefix's package folder is on Debian's sys.path: /usr/local/lib/python3.X/dist-packages.
assert f"/usr/local/lib/{version}/dist-packages" in sys.path, sys.path

code = ("import mjnav, sys\n"
        "assert mjnav.__file__.startswith(sys.argv[1]), mjnav.__file__\n"
        "try:\n"
        "    mjnav.Dataset('no such file.h5')\n"
        "except mjnav.Error as e:\n"
        "    print(e)\n")
env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": package}
r = subprocess.run(["/usr/bin/python3", "-c", code, package], capture_output=True, text=True, timeout=60, env=env,
                   cwd=work)
assert r.returncode == 0, r.stderr
assert "no such file.h5" in r.stdout, r.stdout
r = subprocess.run([os.path.join(work, "bin", "mjnav"), "--version"], capture_output=True, text=True, timeout=60)
assert r.returncode == 0 and r.stdout.strip(), (r.stdout, r.stderr)
shutil.rmtree(work)
print("install: ok")
