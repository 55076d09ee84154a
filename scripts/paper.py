#!/usr/bin/python3
"""Reproduce Hoover & Hess, Physica A 231 (1996) 425 with the ktc apps: Tables 2, 3 and 4 with our
numbers, differences and error bars beside the paper's; the cold/hot limits and the refitted
interpolation formula; the kinetic-model ratio table; Figs. 1-3 as PNG; one index.md to open.
Beyond the paper (--only dense runs just this part): the dense fluid by MD — η, κ, D at the Tables
2/3 state points, η(ρ) and κ(ρ) at kT = 1 against the dilute limit and Enskog (Fig. 4), the N
dependence of the 2D Green–Kubo integrals (Fig. 5), Green–Kubo against SLLOD and heat flow, a
hard-disk-like potential against Enskog, and η(k → 0) of the transverse current against Green–Kubo
in 3D.

    scripts/paper.py [--build build] [--out paper] [--quick] [--threads N] [--only dense]

--quick runs every step with far fewer collisions/steps (the CI form: the layout and the wiring are
checked, not the paper's accuracy). Needs Debian's python3-matplotlib (scripts/install-deps.sh).
"""
import argparse
import csv
import io
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(args, app, *opts):
    """Runs an app with --format csv and returns its rows as dicts (the CSV is also saved)."""
    cmd = [os.path.join(args.build, "apps", app)] + [str(o) for o in opts] + ["--format", "csv"]
    t0 = time.time()
    out = subprocess.run(cmd, check=False, capture_output=True, text=True)
    if out.returncode not in (0, 3):
        sys.exit(f"paper.py: {' '.join(cmd)} failed ({out.returncode}): {out.stderr.strip()}")
    args.log.append((" ".join([app] + [str(o) for o in opts]), time.time() - t0, out.returncode))
    return list(csv.DictReader(io.StringIO(out.stdout)))


def run_parallel(args, commands):
    """Runs several apps at once (each with --format csv); returns their rows in order."""
    procs = []
    t0 = time.time()
    for c in commands:
        cmd = [os.path.join(args.build, "apps", c[0])] + [str(o) for o in c[1:]] + ["--format", "csv"]
        procs.append((c, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)))
    out = []
    for c, p in procs:
        stdout, stderr = p.communicate()
        if p.returncode not in (0, 3):
            sys.exit(f"paper.py: {' '.join(str(x) for x in c)} failed ({p.returncode}): {stderr.strip()}")
        args.log.append((" ".join(str(x) for x in c), time.time() - t0, p.returncode))
        out.append(list(csv.DictReader(io.StringIO(stdout))))
    return out


def save(args, name, rows):
    with open(os.path.join(args.out, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def paper_table(name):
    with open(os.path.join(ROOT, "data", name)) as f:
        return list(csv.DictReader(f))


def fmt(x, digits=5):
    x = float(x)
    return f"{x:.{digits}g}"


def md_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "paper"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", choices=["dense"], help="run only the dense-fluid part (writes dense.md)")
    args = ap.parse_args()
    args.log = []
    os.makedirs(args.out, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_start = time.time()
    th = ["--threads", args.threads]
    q = args.quick
    md = []  # the index, section by section
    if args.only == "dense":
        dense = dense_fluid(args, plt)
        write_index(args, "dense.md", "The dense fluid by molecular dynamics (ktc)", dense, ["fig4_dense.png", "fig5_tails.png"],
                    time.time() - t_start)
        return

    # ---- Table 4: viscosity -------------------------------------------------------------------
    first = run(args, "ktc-viscosity", *th)
    conv = run(args, "ktc-viscosity", "--order", "converged", *th)
    chain = run(args, "ktc-bird", "equilibrium", "--collisions", 20000 if q else 2000000, "--N", 2000 if q else 100000, *th)
    shear = run(args, "ktc-bird", "shear", "--collisions", 200000 if q else 20000000, "--N", 500 if q else 2000, *th)
    if not q:
        # T = 3 and 10 relax slowly (3e4 and 3e5 collisions per stress relaxation time): 2e8
        # collisions each, the two rows side by side.
        long_rows = run_parallel(args, [["ktc-bird", "shear", "--T", T, "--rate", r, "--collisions", 200000000,
                                         "--seed", seed, "--threads", 1] for T, r, seed in ((3, 0.001, 6), (10, 0.0001, 7))])
        shear[5], shear[6] = long_rows[0][0], long_rows[1][0]
    t4 = paper_table("table4_hoover_hess_1996.csv")
    rows4 = []
    for p, f1, c, e, s in zip(t4, first, conv, chain, shear):
        rows4.append({"T": p["T"], "rate": p["rate_2epsdot_over_Gamma1"], "paper_eta_eq": p["eta_eq"],
                      "eta_chain": e["eta"], "eta_chain_error": e["eta_error"], "eta_first": f1["eta"],
                      "paper_eta_noneq": p["eta_noneq"], "eta_shear": s["eta"], "eta_shear_error": s["eta_error"],
                      "eta_converged": c["eta"], "eta_converged_error": c["eta_error"]})
    save(args, "table4.csv", rows4)
    md.append("## Table 4: the dilute-gas viscosity of Lucy's 2D fluid\n")
    md.append(f"Our chain: {'2e4' if q else '2e6'} collisions per row; our shear: {'2e5' if q else '2e7'} collisions per row"
              f"{'' if q else ', 2e8 at T = 3 and 10'}.\n")
    md.append("EQ: the paper's equilibrium estimator and our chain (its expectation is the first Chapman–Enskog "
              "approximation η₁, by quadrature). NONEQ: the paper's shear runs and ours at the same rate 2ε̇/Γ₁ "
              "(they solve the Boltzmann equation; the converged Sonine value is its zero-rate limit). "
              "In brackets: paper relative to ours, and in standard errors σ of our estimate (the paper prints two or three digits).\n")
    tab = []
    for r in rows4:
        se = float(r["eta_chain_error"])
        ss = float(r["eta_shear_error"])
        pe, pn, ec, es = float(r["paper_eta_eq"]), float(r["paper_eta_noneq"]), float(r["eta_chain"]), float(r["eta_shear"])
        tab.append([r["T"], r["rate"], r["paper_eta_eq"],
                    f"{fmt(ec)} ± {fmt(se, 2)} ({(pe / ec - 1) * 100:+.1f} %, {(pe - ec) / se:+.1f}σ)",
                    fmt(r["eta_first"], 6), r["paper_eta_noneq"],
                    f"{fmt(es)} ± {fmt(ss, 2)} ({(pn / es - 1) * 100:+.1f} %, {(pn - es) / ss:+.1f}σ)",
                    fmt(r["eta_converged"], 7)])
    md.append(md_table(["T", "2ε̇/Γ₁", "paper η_EQ", "our chain (paper − ours)", "η₁ (quadrature)", "paper η_NONEQ",
                        "our shear (paper − ours)", "η converged"], tab))

    # ---- limits, refit, kinetic models ----------------------------------------------------------
    limits = run(args, "ktc-viscosity", "--limits")
    refit = run(args, "ktc-viscosity", "--refit", "--T", "log:0.01:10:31", *th)[0]
    save(args, "limits.csv", limits)
    md.append("\n## The cold and hot limits, and the interpolation formula\n")
    md.append(md_table(["limit", "ours", "paper"], [[l["limit"], fmt(l["coefficient"], 6), fmt(l["paper"], 3)] for l in limits]))
    md.append(f"\nRefit of η = a(mkT)^½/h + c(mkT)^½(kTh²)²/h over T = {refit['T_min']} … {refit['T_max']}: "
              f"a = {fmt(refit['a'], 4)}, c = {fmt(refit['c'], 4)} (paper 0.24, 0.94); largest relative residual "
              f"{fmt(float(refit['max_rel_residual']) * 100, 2)} %.\n")
    seq = run(args, "ktc-viscosity", "--sequence", "--T", "0.01,0.3,1,10", "--max-order", 11, *th)
    save(args, "kinetic_models.csv", seq)
    md.append("\n## Kinetic-model ratios (m/k)κ/η in 2D\n")
    md.append("The Boltzmann value from our η and κ at Sonine order 1 (the paper's 4) and converged (order 11), "
              "next to the Krook–Boltzmann (BGK) and Fokker–Planck closed forms.\n")
    kt = []
    for T in ("0.01", "0.3", "1", "10"):
        rs = [r for r in seq if float(r["T"]) == float(T)]
        kt.append([T, fmt(rs[0]["mk_kappa_over_eta"], 5), fmt(rs[-1]["mk_kappa_over_eta"], 5), rs[0]["bgk"],
                   fmt(rs[0]["fokker_planck"], 4)])
    md.append(md_table(["T", "Boltzmann, order 1", "Boltzmann, converged", "BGK", "Fokker–Planck"], kt))

    # ---- Tables 2 and 3 -------------------------------------------------------------------------
    eos_opts = ["--N", 64, "--steps", 200] if q else []
    for number in (3, 2):
        ours = run(args, "ktc-eos", "--table", number, "--virial", *eos_opts, *th)
        save(args, f"table{number}.csv", ours)
        key = "T" if number == 3 else "E_total"
        md.append(f"\n## Table {number}: equation of state, {'isokinetic' if number == 3 else 'isoenergetic'} MD\n")
        rows = []
        for r in ours:
            x = r["T"] if number == 3 else f"{float(r['E_total']):.2f}"
            d_pot = float(r["E_pot"]) - float(r["paper_E_pot"])
            d_pv = float(r["PV_pot"]) - float(r["paper_PV_pot"])
            rows.append([fmt(r["rho"], 3), fmt(x, 3), r["paper_E_pot"], f"{float(r['E_pot']):.4f} ± {float(r['E_pot_error']):.4f}",
                         f"{d_pot:+.4f}", r["paper_PV_pot"], f"{float(r['PV_pot']):.4f} ± {float(r['PV_pot_error']):.4f}",
                         f"{d_pv:+.4f}", f"{float(r['PV_pot_2']):.4f}", f"{float(r['PV_pot_3']):.4f}"])
        md.append(md_table(["ρ", key, "paper Φ/N", "ours", "ours − paper", "paper PV_pot/N", "ours", "ours − paper",
                            "virial, 2 terms", "virial, 3 terms"], rows))

    # ---- Figures --------------------------------------------------------------------------------
    t3 = [r for r in csv.DictReader(open(os.path.join(args.out, "table3.csv")))]
    t2 = [r for r in csv.DictReader(open(os.path.join(args.out, "table2.csv")))]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    for ax, rho in zip(axes.flat, (1, 4, 7, 10)):
        vir = run(args, "ktc-virial", "--T", "log:0.3:12:30", "--rho", rho)
        Tv = [float(r["T"]) for r in vir]
        ax.plot(Tv, [float(r["PV_pot_2"]) for r in vir], "--", label="virial, 2 terms")
        ax.plot(Tv, [float(r["PV_pot_3"]) for r in vir], "-", label="virial, 3 terms")
        for rows, mk, lab in ((t3, "o", "MD, Table 3 (isokinetic)"), (t2, "s", "MD, Table 2 (isoenergetic)")):
            pts = [r for r in rows if float(r["rho"]) == rho]
            ax.errorbar([float(r["T"]) for r in pts], [float(r["PV_pot"]) for r in pts],
                        yerr=[float(r["PV_pot_error"]) for r in pts], fmt=mk, ms=5, capsize=2, label=lab)
        ax.set_xscale("log")
        ax.set_title(f"ρ = {rho} (N/V, h = 1)")
        ax.set_xlabel("kT (reduced units)")
        ax.set_ylabel("potential part of PV/N")
        ax.set_ylim(0, 1.6 * rho / 2 + 0.2)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("Fig. 1: Lucy 2D, potential pressure — simulation against the virial series")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig1_pressure.png"), dpi=110)
    plt.close(fig)

    f2 = run(args, "ktc-scatter", "--fig2")
    hot = run(args, "ktc-scatter", "--E", 1e4, "--b", "0:1:51", "--small-angle")
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for E in (2.5, 5, 10, 20):
        pts = [r for r in f2 if float(r["E"]) == E]
        ax.plot([float(r["b"]) for r in pts], [float(r["E2_sin2_chi"]) for r in pts], label=f"E = {E:g}")
    ax.plot([float(r["b"]) for r in hot], [(1e4 * float(r["chi_small_angle"])) ** 2 for r in hot], "k--",
            label="high-energy limit (E χ)²")
    ax.set_xlabel("impact parameter b / h")
    ax.set_ylabel("E² sin²χ  (E: centre-of-mass energy, m = k = h = 1)")
    ax.set_title("Fig. 2: Lucy 2D scattering")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig2_scattering.png"), dpi=110)
    plt.close(fig)

    grid = run(args, "ktc-viscosity", "--T", "log:0.003:30:40", *th)
    grid_c = run(args, "ktc-viscosity", "--T", "log:0.003:30:40", "--order", "converged", *th)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7, 8), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    Tg = [float(r["T"]) for r in grid]
    e1 = [float(r["eta"]) for r in grid]
    ax.plot(Tg, e1, "-", label="first Chapman–Enskog approximation")
    ax.plot(Tg, [float(r["eta"]) for r in grid_c], "-", label="converged (Sonine order ≤ 11)")
    ax.plot(Tg, [float(r["eta_fit"]) for r in grid], ":", label="paper's formula 0.24√T + 0.94√T·T²")
    a, c = float(refit["a"]), float(refit["c"])
    ax.plot(Tg, [a * math.sqrt(T) + c * math.sqrt(T) * T * T for T in Tg], "--", label=f"refit {a:.3f}√T + {c:.3f}√T·T²")
    T4 = [float(r["T"]) for r in rows4]
    ax.errorbar(T4, [float(r["eta_chain"]) for r in rows4], yerr=[float(r["eta_chain_error"]) for r in rows4],
                fmt="o", capsize=2, label="our Bird chain (EQ)")
    ax.errorbar(T4, [float(r["eta_shear"]) for r in rows4], yerr=[float(r["eta_shear_error"]) for r in rows4],
                fmt="s", capsize=2, label="our Bird shear (NONEQ, paper's rates)")
    ax.plot(T4, [float(r["eta_noneq"]) for r in t4], "x", color="k", label="paper NONEQ")
    ax.plot(T4, [float(r["eta_eq"]) for r in t4], "+", color="k", ms=9, label="paper EQ")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylabel("shear viscosity η (reduced units)")
    ax.set_title("Fig. 3: dilute-gas viscosity of Lucy's 2D fluid (h = m = k = 1)")
    ax.legend(fontsize=7)
    # Lower panel: everything relative to the first approximation, where the differences show.
    f1 = {float(r["T"]): float(r["eta_first"]) for r in rows4}
    bx.plot(Tg, [float(r["eta"]) / e for r, e in zip(grid_c, e1)], "-", color="C1", label="converged / first")
    bx.plot(Tg, [float(r["eta_fit"]) / e for r, e in zip(grid, e1)], ":", color="C2", label="paper's formula / first")
    bx.errorbar(T4, [float(r["eta_chain"]) / f1[T] for r, T in zip(rows4, T4)],
                yerr=[float(r["eta_chain_error"]) / f1[T] for r, T in zip(rows4, T4)], fmt="o", color="C4", capsize=2,
                label="our chain / first")
    bx.errorbar(T4, [float(r["eta_shear"]) / f1[T] for r, T in zip(rows4, T4)],
                yerr=[float(r["eta_shear_error"]) / f1[T] for r, T in zip(rows4, T4)], fmt="s", color="C5", capsize=2,
                label="our shear / first")
    bx.plot(T4, [float(r["eta_noneq"]) / f1[T] for r, T in zip(t4, T4)], "x", color="k", label="paper NONEQ / first")
    bx.plot(T4, [float(r["eta_eq"]) / f1[T] for r, T in zip(t4, T4)], "+", color="k", ms=9, label="paper EQ / first")
    bx.axhline(1, color="C0", lw=0.8)
    bx.set_ylim(0.6, 1.45)
    bx.set_xlabel("kT (reduced units)")
    bx.set_ylabel("η / η₁")
    bx.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig3_viscosity.png"), dpi=110)
    plt.close(fig)

    md += dense_fluid(args, plt)
    write_index(args, "index.md", "Hoover & Hess (1996) reproduced with ktc", md,
                ["fig1_pressure.png", "fig2_scattering.png", "fig3_viscosity.png", "fig4_dense.png", "fig5_tails.png"],
                time.time() - t_start)


def write_index(args, name, title, md, figures, total):
    q = args.quick
    with open(os.path.join(args.out, name), "w") as f:
        f.write(f"# {title}\n\n")
        f.write(f"Made by `scripts/paper.py{' --quick' if q else ''}{' --only ' + args.only if args.only else ''}` in {total:.0f} s "
                f"({'reduced form: few collisions/steps, numbers not at the paper’s accuracy' if q else 'full form'}).\n\n")
        for k, fig in enumerate(figures):
            f.write(f"![{fig}]({fig})\n\n")
        f.write("\n".join(md))
        f.write("\n\n## Commands run\n\n")
        f.write(md_table(["command", "seconds", "exit"], [[f"`{c}`", f"{t:.1f}", rc] for c, t, rc in args.log]))
        f.write("\n")
    print(f"paper.py: wrote {args.out}/{name} in {total:.0f} s")


def pm(r, key, digits=4):
    """value ± error from a row."""
    return f"{fmt(r[key], digits)} ± {fmt(r[key + '_error'], 2)}"


def plot_tails(out, plt, sizes):
    """Fig. 5 from the running integrals the N-dependence runs wrote (running_N*.csv), with ±1σ bands."""
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    for n in sizes:
        rr = list(csv.DictReader(open(os.path.join(out, f"running_N{n}.csv"))))
        t = [float(x["t"]) for x in rr]
        for a, key in ((ax, "eta"), (bx, "kappa")):
            v = [float(x[key]) for x in rr]
            e = [float(x[key + "_error"]) for x in rr]
            a.plot(t, v, label=f"N = {n}")
            a.fill_between(t, [x - y for x, y in zip(v, e)], [x + y for x, y in zip(v, e)], alpha=0.2)
    for a, lab in ((ax, "running η(t)"), (bx, "running κ(t)")):
        a.set_xscale("log")
        a.set_xlabel("cut-off time t")
        a.set_ylabel(lab)
        a.legend(fontsize=7)
    fig.suptitle("Fig. 5: Green–Kubo running integrals against the cut-off, Lucy 2D, ρ = 4, kT = 1 (bands: ±1σ)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_tails.png"), dpi=110)
    plt.close(fig)


def dense_fluid(args, plt):
    """The dense fluid by MD (docs/md_transport.md): returns the markdown section."""
    q = args.quick
    mt = "ktc-md-transport"
    th = ["--threads", args.threads, "--quiet"]
    N = 64 if q else 1024
    md = ["\n## The dense fluid by molecular dynamics (beyond the paper)\n",
          "Lucy 2D, h = m = k = 1, Green–Kubo with N = %d unless stated; errors are standard errors over independent "
          "blocks; docs/md_transport.md explains every column and choice.\n" % N]

    # ---- the Tables 2/3 state points ----
    dilute = run(args, "ktc-viscosity", "--order", "converged", "--T", "0.5,1,2,3.5,6.5,9.5", *th[:2])
    d_eta = {float(r["T"]): float(r["eta"]) for r in dilute}
    d_kap = {float(r["T"]): float(r["kappa"]) for r in dilute}
    grid = []
    for rho in (1, 4, 7, 10):
        for T in (0.5, 3.5, 6.5, 9.5):
            # Δt shrinks like the thermal speed grows; the longest lag follows the dilute relaxation
            # time η₀/(ρkT) (weak scattering at high T: 33 time units at ρ = 1, kT = 9.5), at least 4.
            dt = 0.01 / max(1.0, math.sqrt(T))
            tmax = max(4.0, 6 * d_eta[T] / (rho * T))
            steps = max(40000, int(16 * tmax / dt))
            grid += run(args, mt, "green-kubo", "--rho", rho, "--T", T, "--N", N, "--dt", f"{dt:.4g}",
                        "--steps", 2000 if q else steps, "--t-max", 0.5 if q else f"{tmax:.4g}", "--blocks", 4 if q else 8, *th)
    ens = run(args, mt, "enskog", "--rho", "1,4,7,10", "--T", "0.5,3.5,6.5,9.5", "--N", 64 if q else 512,
              "--steps", 500 if q else 20000, *th)
    save(args, "dense_state_points.csv", grid)
    save(args, "dense_enskog.csv", ens)
    rows = []
    for g, e in zip(grid, ens):
        T = float(g["T"])
        rows.append([fmt(g["rho"], 3), fmt(T, 3), pm(g, "eta"), fmt(d_eta[T], 4), fmt(e["eta"], 4),
                     fmt(float(g["eta"]) / float(e["eta"]), 3), pm(g, "kappa"), fmt(d_kap[T], 4), fmt(e["kappa"], 4),
                     pm(g, "D"), fmt(g["D_msd"], 4), f"{float(g['energy_drift']):.1e}"])
    md.append("### η, κ, D at the state points of Tables 2 and 3\n")
    md.append("Green–Kubo (`ktc-md-transport green-kubo`, Δt = 0.01/max(1, √T), lags up to max(4, 6η₀/ρkT), "
              "at least 16 of them per run, 2 runs × 8 blocks, cut-off where the correlation is lost in its noise); "
              "dilute: converged Chapman–Enskog; Enskog: the hard disk with the same thermal pressure (`enskog`).\n")
    md.append(md_table(["ρ", "kT", "η (MD)", "η dilute", "η Enskog", "MD/Enskog", "κ (MD)", "κ dilute", "κ Enskog",
                        "D (VACF)", "D (MSD)", "energy drift"], rows))

    # ---- η(ρ), κ(ρ) at kT = 1: the dilute link ----
    rhos = (1, 4) if q else (0.25, 0.5, 1, 2, 4, 7, 10)
    line = []
    for rho in rhos:
        tmax = 1 if q else max(4.0, 10.0 / rho)
        steps = 2000 if q else (200000 if rho <= 2 else 60000)
        line += run(args, mt, "green-kubo", "--rho", rho, "--T", 1, "--N", N, "--steps", steps, "--t-max", tmax, *th)
    ens1 = run(args, mt, "enskog", "--rho", ",".join(str(r) for r in rhos), "--T", 1, "--N", 64 if q else 512,
               "--steps", 500 if q else 20000, *th)
    shear = run(args, mt, "shear", "--rho", 4, "--T", 1, "--N", 64 if q else 256, "--rate", "0.1,0.2,0.4",
                "--steps", 1000 if q else 100000, *th)
    save(args, "dense_kT1.csv", line)
    save(args, "dense_kT1_enskog.csv", ens1)
    save(args, "dense_shear_rho4.csv", shear)
    e0, k0 = d_eta[1.0], d_kap[1.0]
    md.append("\n### The dilute link: η(ρ), κ(ρ), ρD(ρ) at kT = 1\n")
    md.append(f"As ρ → 0 the MD values must reach the converged Chapman–Enskog η = {fmt(e0, 5)}, κ = {fmt(k0, 5)} "
              f"(`ktc-viscosity --order converged`) — two independent parts of ktc checking each other. "
              f"ρD is compared with the converged Chapman–Enskog nD₀ = {fmt(float(dilute[1]['nD']), 5)} "
              f"(Sonine order {dilute[1]['nD_order']}).\n")
    nd0 = float(dilute[1]["nD"])
    md.append(md_table(["ρ", "η (MD)", "η/η₀", "κ (MD)", "κ/κ₀", "ρD (VACF)", "ρD/nD₀", "η Enskog", "κ Enskog", "t_cut η, κ"],
                       [[fmt(r["rho"], 3), pm(r, "eta"), fmt(float(r["eta"]) / e0, 3), pm(r, "kappa"),
                         fmt(float(r["kappa"]) / k0, 3), fmt(float(r["rho"]) * float(r["D"]), 4),
                         fmt(float(r["rho"]) * float(r["D"]) / nd0, 3), fmt(e["eta"], 4), fmt(e["kappa"], 4),
                         f"{fmt(r['t_cut_eta'], 3)}, {fmt(r['t_cut_kappa'], 3)}"] for r, e in zip(line, ens1)]))
    z = [r for r in shear if r["kind"] == "zero-rate-fit"]
    md.append("\nSLLOD at ρ = 4, kT = 1 (N = 256): " + ", ".join(f"γ̇ = {fmt(r['rate'], 2)}: η = {pm(r, 'eta')}"
                                                          for r in shear if r["kind"] == "sllod")
              + (f"; zero-rate fit η₀ = {pm(z[0], 'eta')}." if z else "."))

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    xr = [float(r["rho"]) for r in line]
    ax.errorbar(xr, [float(r["eta"]) for r in line], yerr=[float(r["eta_error"]) for r in line], fmt="o", capsize=2,
                label="Green–Kubo MD")
    ax.plot(xr, [float(e["eta"]) for e in ens1], "s--", label="Enskog (equivalent hard disk)")
    ax.axhline(e0, color="k", lw=0.8, label=f"dilute, converged ({fmt(e0, 4)})")
    if z:
        ax.errorbar([4.1], [float(z[0]["eta"])], yerr=[float(z[0]["eta_error"])], fmt="D", capsize=2, label="SLLOD, zero rate")
    ax.set_xscale("log")
    ax.set_xlabel("N h²/V")
    ax.set_ylabel("shear viscosity η")
    ax.legend(fontsize=7)
    bx.errorbar(xr, [float(r["kappa"]) for r in line], yerr=[float(r["kappa_error"]) for r in line], fmt="o", capsize=2,
                label="Green–Kubo MD")
    bx.plot(xr, [float(e["kappa"]) for e in ens1], "s--", label="Enskog")
    bx.axhline(k0, color="k", lw=0.8, label=f"dilute, converged ({fmt(k0, 4)})")
    bx.set_xscale("log")
    bx.set_xlabel("N h²/V")
    bx.set_ylabel("heat conductivity κ")
    bx.legend(fontsize=7)
    fig.suptitle("Fig. 4: Lucy 2D at kT = 1 — dense-fluid MD, the dilute limit and Enskog")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig4_dense.png"), dpi=110)
    plt.close(fig)

    # ---- N dependence (2D long-time tails) ----
    sizes = (64, 128) if q else (256, 1024, 4096)
    nrows = []
    for n in sizes:
        f = os.path.join(args.out, f"running_N{n}.csv")
        nrows += run(args, mt, "green-kubo", "--rho", 4, "--T", 1, "--N", n, "--steps", 1000 if q else max(40000, 100000 * 1024 // (4 * n)),
                     "--t-max", 1 if q else 16, "--no-diffusion", "--running", f, *th)
    plot_tails(args.out, plt, sizes)
    md.append("\n### System size and the 2D long-time tails (ρ = 4, kT = 1)\n")
    md.append(md_table(["N", "η at its cut-off", "t_cut η", "κ at its cut-off", "t_cut κ"],
                       [[r["N"], pm(r, "eta"), fmt(r["t_cut_eta"], 3), pm(r, "kappa"), fmt(r["t_cut_kappa"], 3)] for r in nrows]))

    # ---- κ: Green–Kubo against heat flow ----
    hk = []
    for dim, n_gk, n_hf, el in ((2, 1024, 1024, 4), (3, 1000, 3072, 6)):
        pot = f"lucy:dim={dim}"
        g = run(args, mt, "green-kubo", "--potential", pot, "--N", 64 if q else n_gk, "--steps", 1000 if q else 60000,
                "--t-max", 1 if q else 8, "--no-diffusion", *th)[0]
        h = run(args, mt, "heat", "--potential", pot, "--N", 256 if q else n_hf, "--elongation", el,
                "--slabs", 16 if q else 8 * el, "--steps", 1000 if q else 20000, *th)[0]
        hk.append([dim, f"{pm(g, 'kappa')} (N = {g['N']}, t_cut {fmt(g['t_cut_kappa'], 3)})",
                   f"{pm(h, 'kappa')} (N = {h['N']}, Lx/Ly = {el}, T_hot/T_cold = {fmt(h['T_hot'], 3)}/{fmt(h['T_cold'], 3)})"])
    md.append("\n### κ by Green–Kubo and by heat flow (Müller-Plathe), ρ = 4, kT = 1\n")
    md.append(md_table(["D", "Green–Kubo κ", "heat-flow κ"], hk))

    # ---- hard-disk-like: the truncated inverse power n = 48 at packing ≈ 0.3 ----
    ipl = "ipl:n=48,rc=1.2"
    hg = run(args, mt, "green-kubo", "--potential", ipl, "--rho", 0.38, "--N", N, "--dt", 0.002,
             "--steps", 2000 if q else 100000, "--t-max", 0.4 if q else 4, "--blocks", 4 if q else 8, *th)[0]
    he = run(args, mt, "enskog", "--potential", ipl, "--rho", 0.38, "--N", 64 if q else 1024, "--dt", 0.002,
             "--steps", 500 if q else 20000, *th)[0]
    md.append("\n### A hard-disk-like fluid: ε(σ/r)⁴⁸ truncated at 1.2σ, ρσ² = 0.38, kT = ε\n")
    md.append(md_table(["", "η", "κ", "D"],
                       [["MD (Green–Kubo)", pm(hg, "eta"), pm(hg, "kappa"), pm(hg, "D")],
                        ["Enskog (equivalent disk σ = %s, packing %s)" % (fmt(he["sigma"], 4), fmt(he["packing"], 3)),
                         fmt(he["eta"], 4), fmt(he["kappa"], 4), fmt(he["D"], 4)],
                        ["MD / Enskog", fmt(float(hg["eta"]) / float(he["eta"]), 3), fmt(float(hg["kappa"]) / float(he["kappa"]), 3),
                         fmt(float(hg["D"]) / float(he["D"]), 3)]]))
    return md + eta_k_section(args)


def eta_k_section(args):
    """η(k) of the transverse current: its k → 0 fit against Green–Kubo, Lucy 3D ρ = 4, kT = 1 (issue 32;
    docs/md_transport.md, "η(k)": there two seeds, here one)."""
    q, mt, th = args.quick, "ktc-md-transport", ["--threads", args.threads, "--quiet"]
    state = ["--potential", "lucy:dim=3", "--rho", 4, "--T", 1]
    tc = run(args, mt, "transverse-current", *state, "--N", 500 if q else 4000, "--elongation", 4,
             "--steps", 2000 if q else 340000, "--equilibration", 200 if q else 20000, "--blocks", 4 if q else 16,
             "--t-max", 2 if q else 70, *th)[0]
    gk = run(args, mt, "green-kubo", *state, "--N", 64 if q else 1000, "--runs", 2, "--blocks", 4 if q else 8,
             "--steps", 2000 if q else 300000, "--t-max", 0.5 if q else 10, "--no-diffusion", *th)[0]
    save(args, "eta_k_3d.csv", [tc])
    diff = float(tc["eta0"]) - float(gk["eta"])
    err = math.hypot(float(tc["eta0_error"]), float(gk["eta_error"]))
    rows = [[fmt(tc[f"k{n}"], 3), pm(tc, f"eta_k{n}")] for n in (1, 2, 3)]
    return ["\n### η(k) by the transverse current against Green–Kubo (Lucy 3D, ρ = 4, kT = 1)\n",
            f"`transverse-current`, N = {tc['N']} in a box 4 × as long as wide: η(k) at its three smallest "
            f"wavevectors, and the fit η0 − a k²: η0 = {pm(tc, 'eta0')} ({tc['status']}); Green–Kubo (N = {gk['N']}): "
            f"η = {pm(gk, 'eta')}; difference {fmt(diff, 3)} ± {fmt(err, 3)}.\n",
            md_table(["k", "η(k)"], rows)]


if __name__ == "__main__":
    main()
