#!/usr/bin/python3
"""Measures MuJoCo's cost per physics step on the EROS body next to Bullet's (eros).

A measuring stick, outside the build (scripts/mujoco/README.md). Runs, one at a time:
the MJCF scenes (urdf_to_mjcf.py), the replay program (replay.c, built with cc), the eros
traces, callgrind for instruction counts, and timed runs (median CPU of --runs runs);
prints the results as a Markdown table and writes every figure to WORK/results.json.

    /usr/bin/python3 scripts/mujoco/measure.py [--eros build/eros] [--work /tmp/mj] [--runs 5]

Standard library only; needs cc, libmujoco-dev, valgrind (callgrind_annotate).
"""

import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SERVO_SETTINGS = '{"servos":{"servo_kp_nm_per_rad":30,"servo_kd_nms_per_rad":0.3}}'
PHYSICS_STEP_S = 0.002


def log(*what):
    print("measure:", *what, file=sys.stderr, flush=True)


def run(cmd, **kw):
    """Runs cmd; returns (stdout, CPU seconds user+sys of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"measure: {' '.join(cmd)} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.stdout, cpu


def last_json(text):
    return json.loads([l for l in text.splitlines() if l.startswith("{")][-1])


def callgrind(cmd, toggle, out_file, top=5):
    """Instructions (Ir) collected inside `toggle`, the program's output, the top functions by self cost."""
    stdout, _ = run(["valgrind", "--tool=callgrind", f"--toggle-collect={toggle}", f"--callgrind-out-file={out_file}"]
                    + cmd)
    annotated, _ = run(["callgrind_annotate", out_file])
    total = None
    functions = []
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$", line)
        if not m:
            continue
        ir = int(m.group(1).replace(",", ""))
        if m.group(2).startswith("PROGRAM TOTALS"):
            total = ir
        elif total is not None and len(functions) < top:
            name = re.sub(r"^[^:]*:", "", m.group(2).split(" [")[0], count=1)  # drop "file:" and "[library]"
            functions.append({"function": name, "ir": ir, "share": ir / total})
    if total is None:
        raise SystemExit(f"measure: no PROGRAM TOTALS in callgrind_annotate {out_file}")
    return total, stdout, functions


# Where the instructions go (inclusive counts: a function and everything it calls).
PHASES = {
    "mujoco": ["mj_fwdPosition", "mj_kinematics", "mj_collision", "mj_makeConstraint", "mj_fwdVelocity",
               "mj_fwdActuation", "mj_fwdAcceleration", "mj_fwdConstraint", "mj_Euler"],
    "bullet": ["btCollisionWorld::performDiscreteCollisionDetection", "btMultiBodyDynamicsWorld::solveExternalForces",
               "btMultiBodyConstraintSolver::convertMultiBodyContact", "eros::robot_model::JointServo::createConstraintRows",
               "btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations",
               "btMultiBodyDynamicsWorld::integrateTransforms", "btMultiBodyDynamicsWorld::predictUnconstraintMotion"],
}


def phases(out_file, names):
    annotated, _ = run(["callgrind_annotate", "--inclusive=yes", out_file])
    found = {}
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+[^:]*:([^( \[]+)", line)
        if m and m.group(2) in names and m.group(2) not in found:
            found[m.group(2)] = int(m.group(1).replace(",", ""))
    return found


def sole_contacts(trace_path):
    """Mean number of loaded sole corners per tick (Bullet's sole contacts; Sp_1..8 > 0)."""
    n = loaded = 0
    with open(trace_path) as f:
        for line in f:
            m = re.search(r'"sole_force_n":\[([^\]]*)\]', line)
            if m:
                n += 1
                loaded += sum(1 for v in m.group(1).split(",") if float(v) > 0)
    return loaded / n if n else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--eros", default="build/eros", help="the eros binary (a Release build)")
    ap.add_argument("--work", default="/tmp/mj", help="folder for scenes, traces, callgrind files, results")
    ap.add_argument("--runs", type=int, default=5, help="timed runs per configuration (median)")
    ap.add_argument("--no-callgrind", action="store_true", help="timings only")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    w = lambda name: os.path.join(args.work, name)

    # Scenes, the replay program, the traces.
    scenes = {"newton": w("eros_mj.xml"), "pgs10": w("eros_mj_pgs10.xml")}
    run(["/usr/bin/python3", os.path.join(HERE, "urdf_to_mjcf.py"), "-o", scenes["newton"]])
    run(["/usr/bin/python3", os.path.join(HERE, "urdf_to_mjcf.py"), "--solver", "PGS", "--iterations", "10", "-o",
         scenes["pgs10"]])
    replay = w("replay")
    run(["cc", "-O2", "-Wall", os.path.join(HERE, "replay.c"), "-lmujoco", "-lm", "-o", replay])
    # Bullet's own solver at 2 ms / 10 iterations (the physics before the joint-space solver,
    # results/physics/legacy_2ms10.json), with each servo model in turn.
    with open(os.path.join(HERE, "..", "..", "results", "physics", "legacy_2ms10.json")) as f:
        legacy = json.load(f)
    def legacy_with(servos):
        settings = json.loads(json.dumps(legacy))
        settings["servos"] = servos
        return json.dumps(settings)
    bullet = {
        "motor": [args.eros, "eval", "--settings", legacy_with({"mode": "motor"})],
        "servo": [args.eros, "eval", "--settings", legacy_with(dict(json.loads(SERVO_SETTINGS)["servos"], mode="servo"))],
        # explicit torques: no servo rows, as MuJoCo's actuators
        "pd": [args.eros, "eval", "--settings", legacy_with({"mode": "pd"})],
    }
    traces = {name: w(f"trace_{name}.jsonl") for name in bullet}
    episodes = {}
    for name, cmd in bullet.items():
        out, _ = run(cmd + ["--trace", traces[name]])
        episodes[name] = last_json(out)
    # The first 3 s of the motor trace (header + 1500 ticks): MuJoCo before its fall.
    with open(traces["motor"]) as src, open(w("trace_motor_3s.jsonl"), "w") as dst:
        for k, line in enumerate(src):
            if k > 1500:
                break
            dst.write(line)
    mujoco = {
        "newton": [replay, scenes["newton"], traces["motor"]],
        "newton_3s": [replay, scenes["newton"], w("trace_motor_3s.jsonl")],
        "pgs10": [replay, scenes["pgs10"], traces["motor"]],
    }

    results = {"episodes": episodes, "bullet": {}, "mujoco": {}, "load_average_start": os.getloadavg()}
    for name, ep in episodes.items():
        results["bullet"][name] = {"steps": round(ep["sim_seconds"] / PHYSICS_STEP_S), "sim_seconds": ep["sim_seconds"],
                                   "fell": ep["fell"], "distance_m": ep["distance_m"],
                                   "mean_sole_contacts": sole_contacts(traces[name])}

    # Instruction counts.
    if not args.no_callgrind:
        for name, cmd in mujoco.items():
            log("callgrind mj_step:", name)
            ir, out, top = callgrind(cmd, "mj_step", w(f"callgrind.mujoco.{name}.out"))
            r = last_json(out)
            results["mujoco"][name] = {"ir": ir, "steps": r["steps"], "ir_per_step": ir / r["steps"], "top": top,
                                       "replay": r,
                                       "phases": phases(w(f"callgrind.mujoco.{name}.out"), PHASES["mujoco"])}
        for name, cmd in bullet.items():
            b = results["bullet"][name]
            for part, toggle in (("step_physics", "eros::evaluator::step_physics*"),
                                 ("run_episode", "eros::evaluator::run_episode*")):
                log(f"callgrind {part}:", name)
                ir, out, top = callgrind(cmd, toggle, w(f"callgrind.bullet.{name}.{part}.out"))
                if round(last_json(out)["sim_seconds"] / PHYSICS_STEP_S) != b["steps"]:
                    raise SystemExit("measure: the episode under valgrind differs from the plain run")
                b[part] = {"ir": ir, "ir_per_step": ir / b["steps"], "top": top}
                if part == "step_physics":
                    b[part]["phases"] = phases(w(f"callgrind.bullet.{name}.{part}.out"), PHASES["bullet"])

    # Timings: median CPU of --runs runs, alternating the configurations.
    cpu = {f"mujoco.{n}": [] for n in mujoco} | {f"bullet.{n}": [] for n in bullet} | {"bullet.startup": []}
    loop = {n: [] for n in mujoco}
    for k in range(args.runs):
        log(f"timed round {k + 1}/{args.runs}")
        for name, cmd in mujoco.items():
            out, seconds = run(cmd)
            cpu[f"mujoco.{name}"].append(seconds)
            loop[name].append(last_json(out)["loop_cpu_ms"] / 1e3)
        for name, cmd in bullet.items():
            cpu[f"bullet.{name}"].append(run(cmd)[1])
        cpu["bullet.startup"].append(run(bullet["motor"] + ["--seconds", str(PHYSICS_STEP_S)])[1])
    med = {k: statistics.median(v) for k, v in cpu.items()}
    results["timing"] = {"runs": args.runs, "process_cpu_s": cpu, "mujoco_loop_cpu_s": loop}
    for name in mujoco:
        steps = results["mujoco"].get(name, {}).get("steps") or last_json(run(mujoco[name])[0])["steps"]
        results["mujoco"].setdefault(name, {})["steps"] = steps
        results["mujoco"][name]["process_cpu_s"] = med[f"mujoco.{name}"]
        results["mujoco"][name]["loop_cpu_s"] = statistics.median(loop[name])
        results["mujoco"][name]["us_per_step"] = 1e6 * statistics.median(loop[name]) / steps
    for name in bullet:
        b = results["bullet"][name]
        b["process_cpu_s"] = med[f"bullet.{name}"]
        b["episode_cpu_s"] = med[f"bullet.{name}"] - med["bullet.startup"]  # minus URDF load, start-up, output
        b["us_per_step"] = 1e6 * b["episode_cpu_s"] / b["steps"]
    results["timing"]["bullet_startup_cpu_s"] = med["bullet.startup"]

    results["load_average_end"] = os.getloadavg()
    with open(w("results.json"), "w") as f:
        json.dump(results, f, indent=1)

    # The table.
    def ir(v):
        return f"{v / 1e3:,.0f} k" if v else "—"

    rows = []
    for name, label in (("newton", "MuJoCo 2.2.2, Newton (default), 9 s replay"),
                        ("newton_3s", "MuJoCo, Newton, first 3 s only (before its fall)"),
                        ("pgs10", "MuJoCo, PGS 10 iterations, 9 s replay")):
        r = results["mujoco"][name]
        per = r.get("ir_per_step")
        rows.append((label, r["steps"], ir(per), "—", f"{r['us_per_step']:.1f}",
                     f"{r['us_per_step'] * 4500 / 1e3:.0f}", f"{r['process_cpu_s'] * 1e3:.0f}"))
    for name, label in (("motor", "Bullet (eros), motor servos (the earlier default: Bullet's solver, 2 ms / 10)"),
                        ("servo", "Bullet (eros), servo kp 30, kd 0.3"),
                        ("pd", "Bullet (eros), pd: explicit torques, no servo rows")):
        b = results["bullet"][name]
        step = b.get("step_physics", {}).get("ir_per_step")
        episode = b.get("run_episode", {}).get("ir_per_step")
        rows.append((label, b["steps"], ir(step), ir(episode), f"{b['us_per_step']:.1f}",
                     f"{b['us_per_step'] * 4500 / 1e3:.0f}", f"{b['process_cpu_s'] * 1e3:.0f}"))
    head = ("configuration", "steps run", "Ir / physics step", "Ir / step, whole episode", "CPU µs / step",
            "CPU ms per 9 s episode (µs/step × 4500)", "process CPU ms, as run")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print("| " + " | ".join(str(c) for c in r) + " |")
    print()
    print(f"(CPU: median of {args.runs} runs; load average {results['load_average_start'][0]:.2f} at the start, "
          f"{results['load_average_end'][0]:.2f} at the end)")
    for name in bullet:
        b = results["bullet"][name]
        print(f"Bullet {name}: {b['sim_seconds']} s simulated, fell {b['fell']}, distance {b['distance_m']:.3f} m, "
              f"{b['mean_sole_contacts']:.2f} loaded sole corners per tick")
        sp = b.get("step_physics", {})
        for t in sp.get("top", []):
            print(f"  step_physics top: {t['ir'] / b['steps'] / 1e3:8.1f} k/step {100 * t['share']:5.1f} %  {t['function']}")
        for f, v in sp.get("phases", {}).items():
            print(f"  step_physics phase: {v / b['steps'] / 1e3:8.1f} k/step {100 * v / sp['ir']:5.1f} %  {f} (inclusive)")
    for name in mujoco:
        r = results["mujoco"][name]
        rp = r.get("replay") or {}
        if rp:
            print(f"MuJoCo {name}: fell {rp['fell']} at {rp['fall_time_s']} s, distance {rp['distance_m']:.3f} m "
                  f"(Bullet {rp['bullet_distance_m']:.3f} m), {rp['mean_contacts']:.2f} contacts, "
                  f"{rp['mean_constraint_rows']:.1f} rows, {rp['mean_solver_iterations']:.2f} solver iterations per step")
        for t in r.get("top", []):
            print(f"  mj_step top: {t['ir'] / r['steps'] / 1e3:8.1f} k/step {100 * t['share']:5.1f} %  {t['function']}")
        for f, v in r.get("phases", {}).items():
            print(f"  mj_step phase: {v / r['steps'] / 1e3:8.1f} k/step {100 * v / r['ir']:5.1f} %  {f} (inclusive)")


if __name__ == "__main__":
    main()
