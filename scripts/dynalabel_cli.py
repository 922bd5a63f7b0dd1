"""What the project's Python scripts share: their command-line options and running dynalabel-cli."""
import json, os, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def take_option(args, name, default):
    """The value after `name` in `args` (both removed from it), or `default`."""
    if name in args:
        i = args.index(name)
        value = args[i + 1]
        del args[i:i + 2]
        return value
    return default


def cli_path(args):
    """dynalabel-cli of the build folder given by --build (default: the project's build/)."""
    return os.path.join(take_option(args, "--build", os.path.join(ROOT, "build")), "app",
                        "dynalabel-cli")


def run_cli(cli, *cli_args):
    """Runs the CLI; exits with its stderr when it fails, returns its JSON when asked for it."""
    r = subprocess.run([cli, *cli_args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed: {' '.join(cli_args)}\n{r.stderr[-2000:]}")
    return json.loads(r.stdout) if "--json" in cli_args else None
