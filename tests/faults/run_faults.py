#!/usr/bin/env python3
"""The fault and bad-input suite (docs/faults.md): one driver over the case files in this folder.

Usage: run_faults.py --app NAME=PATH ... [--report FILE] CASEFILE.json ...

A case file names an app, the arguments of a small valid run ("base"), the kind of every option
("options": generated bad values for each kind, each expected to exit 2), and explicit cases.
Every case ends in one of the documented outcomes (docs/apps.md, "Exit status"):
  0  a table on stdout, every status column "ok";
  2  one line "<app>: error: ..." on stderr and nothing on stdout;
  3  the table on stdout with a status that is not ok, one warning line on stderr;
  4  one line "<app>: failed: ..." (or "interrupted") on stderr, the reason.
"contract" accepts any of them (extreme but valid input); in every case the program must end
within its time limit, not by a signal, and without a sanitizer report.

A case: {"args": [...], "expect": 0|2|3|4|"contract", "category": "...", "why": "...",
         "base": false (do not prepend the file's base), "timeout": s,
         "stdout": "/dev/full" | "closed" | "broken_pipe" (a pipe whose reader has gone),
         "stderr_empty": true (exit 4 with nothing on stderr: stdout's reader went away), "files": {"name": "text"}, "signal": ["TERM", after_s],
         "status": "unstable" (some row has it), "stderr_has": "..." or ["...", ...] (each), "stdout_has": "...",
         "not_stdout_has": "...", "env": {...}, "then": [further args, run after in the same tmp],
         "same_stdout_as": [another full argument list that must print exactly the same]}
In args and files, {tmp} is the case's own temporary folder, {faults} this folder.
"""
import argparse
import csv
import io
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))

# Bad values by option kind: each must be refused (exit 2) wherever that kind appears.
BAD = {
    "count": ["", "abc", "-1", "0", "1.5", "nan", "inf", "99999999999999999999", "0x10", "1e400"],
    "budget": ["", "abc", "1.5", "nan", "inf", "1e400", "99999999999999999999", "0x10"],
    "nonneg_count": ["", "abc", "-5", "1.5", "nan", "99999999999999999999"],
    "positive": ["", "abc", "0", "-1", "nan", "inf", "-inf", "1e400", "1,2"],
    "nonneg": ["", "abc", "-1", "nan", "inf", "1e400"],
    "real": ["", "abc", "nan", "inf", "1e400"],
    "unit_interval": ["", "abc", "0", "1", "-0.5", "2", "nan", "inf"],
    "positive_list": ["", ",", "1,,2", "nan", "-1", "0", "inf", "1e400", "1:2:0", "log:0:1:3", "1:2:1.5",
                      "1:2:1e9", "abc", "1;2"],
    "nonneg_list": ["", ",", "nan", "-1", "inf", "abc", "1:2:0"],
    "threads": ["", "0", "-1", "1.5", "abc", "100000"],
    "seed": ["", "-1", "abc", "1.5", "99999999999999999999999"],
    "format": ["", "xml", "TABLES", "csv,json"],  # any case is accepted ("TABLE"), not another word
    "units": ["", "cgs", "S.I."],  # any case is accepted ("SI")
    "columns": ["", ",", "T,,eta", "nosuch", "ETA"],  # names as in the header, exactly
    "potential": ["", ":", "nosuch", "lucy:", "lucy:h", "lucy:h=", "lucy:h=1,h=2", "lucy:h=nan", "lucy:h=-1",
                  "lucy:h=1e400", "lucy:=1", "lucy:h=1;dim=2", "lucy:dim=2.5", "lucy:dim=4", "lucy:foo=1",
                  "table:file=/nonexistent", "table:file=/dev/zero", "table:file=/dev/null", "table:file="],
}


class Failure(Exception):
    pass


def expand(x, tmp):
    return x.replace("{tmp}", tmp).replace("{faults}", HERE)


def status_cells(out):
    """The values of every "status" column in a table, csv or json output (None: no such column)."""
    out = out.strip()
    if not out:
        return None
    if out.startswith("{"):
        try:
            out.encode("utf-8")
        except UnicodeEncodeError as e:
            raise Failure(f"JSON output is not valid UTF-8 (RFC 8259): {e}")
        try:
            rows = json.loads(out)["rows"]
        except (ValueError, KeyError) as e:
            raise Failure(f"stdout is not the JSON the app promises: {e}")
        return [r["status"] for r in rows if "status" in r] or None
    lines = [ln for ln in out.splitlines() if ln and not ln.startswith("#")]
    if "," in lines[0]:
        rows = list(csv.DictReader(io.StringIO("\n".join(lines))))
        return [r["status"] for r in rows if "status" in r and r["status"] is not None] or None
    head = lines[0].split()
    if "status" not in head:
        return None
    j = head.index("status")
    return [ln.split()[j] for ln in lines[1:] if len(ln.split()) > j]


def one_line(err):
    e = err.strip()
    return e != "" and "\n" not in e


def check(case, rc, out, err, app):
    expect = case.get("expect", "contract")
    for marker in ("AddressSanitizer", "LeakSanitizer", "runtime error:", "Segmentation fault", "terminate called"):
        if marker in err:
            raise Failure(f"sanitizer or crash report ({marker}):\n{err[-3000:]}")
    if rc < 0:
        raise Failure(f"killed by signal {-rc}")
    if rc not in (0, 2, 3, 4):
        raise Failure(f"exit status {rc} is not one of the documented 0, 2, 3, 4")
    if expect != "contract" and rc != expect:
        raise Failure(f"exit status {rc}, expected {expect}")
    statuses = status_cells(out) if rc in (0, 3) and case.get("stdout") is None else None
    if rc == 0:
        if statuses is not None and any(s != "ok" for s in statuses):
            raise Failure(f"exit 0 with a status that is not ok: {statuses}")
        if case.get("stdout") is None and not out.strip():
            raise Failure("exit 0 with nothing on stdout")
    elif rc == 2:
        if not one_line(err) or "error" not in err:
            raise Failure(f"exit 2 without a one-line error on stderr: {err!r}")
        if out.strip():
            raise Failure(f"exit 2 with output on stdout: {out[:300]!r}")
    elif rc == 3:
        if case.get("stdout") is None:
            if not out.strip():
                raise Failure("exit 3 without the table on stdout")
            if statuses is not None and all(s == "ok" for s in statuses):
                raise Failure(f"exit 3 but every status is ok: {statuses}")
        if not one_line(err):
            raise Failure(f"exit 3 without a one-line warning on stderr: {err!r}")
    elif rc == 4 and case.get("stderr_empty"):
        if err.strip():
            raise Failure(f"exit 4 with stderr, expected none: {err!r}")
    elif rc == 4:
        if not one_line(err):
            raise Failure(f"exit 4 without a one-line reason on stderr: {err!r}")
    if "status" in case and (statuses is None or case["status"] not in statuses):
        raise Failure(f"no row with status {case['status']}: {statuses}")
    for key, where, text in (("stderr_has", err, "stderr"), ("stdout_has", out, "stdout")):
        wanted = case.get(key, [])
        for w in [wanted] if isinstance(wanted, str) else wanted:  # a text, or a list of texts all there
            if w not in where:
                raise Failure(f"{text} lacks {w!r}: {where[-500:]!r}")
    if "not_stdout_has" in case and case["not_stdout_has"] in out:
        raise Failure(f"stdout has {case['not_stdout_has']!r}")


def run_once(cmd, case, tmp, timeout):
    env = dict(os.environ, **{k: expand(v, tmp) for k, v in case.get("env", {}).items()})
    stdout_mode = case.get("stdout")
    if stdout_mode == "/dev/full":
        stdout = open("/dev/full", "w")
    elif stdout_mode == "closed":
        stdout = None
    elif stdout_mode == "broken_pipe":  # as `app | head -1` once head has exited
        reader, stdout = os.pipe()
        os.close(reader)
    else:
        stdout = subprocess.PIPE
    kwargs = dict(stdout=stdout, stderr=subprocess.PIPE, cwd=tmp, env=env, start_new_session=True)
    if stdout_mode == "closed":  # the child starts with file descriptor 1 closed
        kwargs["stdout"] = subprocess.DEVNULL
        kwargs["preexec_fn"] = lambda: os.close(1)
        del kwargs["start_new_session"]
    p = subprocess.Popen(cmd, **kwargs)
    if stdout_mode == "broken_pipe":
        os.close(stdout)
    try:
        if "signal" in case:
            name, after = case["signal"]
            time.sleep(after)
            p.send_signal(getattr(signal, "SIG" + name))
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL) if "preexec_fn" not in kwargs else p.kill()
        p.communicate()
        raise Failure(f"did not end within {timeout} s")
    finally:
        if stdout_mode == "/dev/full":
            stdout.close()
    # bytes that are not UTF-8 (a user's path echoed in a table) kept as surrogates; JSON must have none
    return p.returncode, (out or b"").decode("utf-8", errors="surrogateescape"), (err or b"").decode("utf-8", errors="replace")


def without(base, args):
    """The base arguments less every option the case gives itself (so that a case's value is the
    one the app sees, not a duplicate the parser refuses for another reason)."""
    given = {a.split("=", 1)[0] for a in args if a.startswith("--")}
    out, k = [], 0
    while k < len(base):
        takes_value = k + 1 < len(base) and not base[k + 1].startswith("--")
        item = base[k:k + 2] if takes_value else base[k:k + 1]
        if base[k] not in given:
            out += item
        k += len(item)
    return out


def run_case(spec, case, apps, default_timeout):
    app = case.get("app", spec["app"])
    with tempfile.TemporaryDirectory(prefix="ktc-fault-") as tmp:
        for name, text in case.get("files", {}).items():
            with open(os.path.join(tmp, name), "w") as f:
                f.write(expand(text, tmp))
        if "same_stdout_as" in case:  # determinism: another command line must print the same
            other = [apps[app]] + case.get("subcommand", spec.get("subcommand", [])) + \
                    [expand(a, tmp) for a in case["same_stdout_as"]]
            _, reference, _ = run_once(other, case, tmp, case.get("timeout", default_timeout))
        steps = [case["args"]] + case.get("then", [])
        for k, args in enumerate(steps):
            sub = case.get("subcommand", spec.get("subcommand", []))
            base = without(spec.get("base", []), args) if case.get("base", True) else []
            cmd = [apps[app]] + sub + base + [expand(a, tmp) for a in args]
            rc, out, err = run_once(cmd, case, tmp, case.get("timeout", default_timeout))
            if k + 1 < len(steps):
                continue
            check(case, rc, out, err, app)
            if "same_stdout_as" in case and out != reference:
                raise Failure(f"stdout differs from that of {' '.join(case['same_stdout_as'])}")
        return rc


def generated(spec):
    """For every option of the file, its kind's bad values, each expected to exit 2."""
    cases = []
    for option, kind in spec.get("options", {}).items():
        for bad in BAD[kind]:
            cases.append({"args": [option, bad], "expect": 2, "category": "bad input (generated)",
                          "why": f"{option} {kind}"})
            if bad.startswith("-") or bad == "":
                cases[-1]["args"] = [f"{option}={bad}"]
    return cases


# The state-point methods of the library's registry (ktc._ktc.methods(), from --methods PYTHONPATH):
# each is a spec of its own over a short run, its option kinds the description's (a flag takes no
# value). A new method is covered without a case file.
METHOD_BASE = ["--N", "64", "--steps", "400", "--threads", "1", "--quiet"]
FAULT_KIND = {"real": "real", "positive": "positive", "nonnegative": "nonneg", "count": "count",
              "whole": "nonneg_count", "seed": "seed"}


def method_specs(python_path):
    """[(label, spec)]: one spec per state-point method of the registry."""
    sys.path.insert(0, python_path)
    import ktc
    out = []
    for name, m in ktc._ktc.methods().items():
        if not m["state_point"]:
            continue
        options = {o["app_option"]: FAULT_KIND[o["kind"]] for o in m["options"] if o["kind"] in FAULT_KIND}
        out.append((f"methods[{m['subcommand']}]", {"app": "ktc-md-transport", "subcommand": [m["subcommand"]],
                                                    "base": METHOD_BASE, "options": options}))
    return out


def specs(files, python_path):
    """[(path, spec)]: each case file's spec, then the registry's methods (with --methods)."""
    out = []
    for path in files:
        with open(path) as f:
            out.append((path, json.load(f)))
    return out + (method_specs(python_path) if python_path else [])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--app", action="append", default=[], help="NAME=PATH of an app")
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--report", help="append the counts by category (JSON lines) to this file")
    ap.add_argument("--methods", help="the Python package's directory: also run the registry's methods")
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    apps = {k: os.path.abspath(v) for k, v in (x.split("=", 1) for x in a.app)}
    failures, counts, slow = [], {}, []
    for path, spec in specs(a.files, a.methods):
        if spec["app"] not in apps:
            print(f"skip {path}: {spec['app']} not given", file=sys.stderr)
            continue
        for case in generated(spec) + spec.get("cases", []):
            cat = case.get("category", "bad input")
            tried, handled = counts.get(cat, (0, 0))
            label = f"{os.path.basename(path)}: {' '.join(case['args'])}"
            t0 = time.monotonic()
            try:
                run_case(spec, case, apps, a.timeout)
                counts[cat] = (tried + 1, handled + 1)
            except Failure as e:
                counts[cat] = (tried + 1, handled)
                failures.append(f"{label}\n    {case.get('why', '')}\n    {e}")
            slow.append((time.monotonic() - t0, label))
    for seconds, label in sorted(slow, reverse=True)[:5]:  # where the suite's time goes
        print(f"slowest: {seconds:6.2f} s  {label}")
    for cat, (tried, handled) in sorted(counts.items()):
        print(f"{cat}: {handled}/{tried} handled")
    if a.report:
        with open(a.report, "a") as f:
            f.write(json.dumps({"files": a.files, "counts": counts}) + "\n")
    for msg in failures:
        print("FAIL " + msg)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
