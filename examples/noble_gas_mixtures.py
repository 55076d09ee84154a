"""Noble-gas mixtures with Lennard-Jones and Lorentz-Berthelot against measurements
(docs/mixtures.md, "Real gases"). Units: length Å, energy k_B·K, mass u — so T is in kelvin,
and n·D comes out in 1/(Å τ) with τ = Å (u/(k_B K))^½; D at pressure p is n·D / n, n = p/(k_B T).

    PYTHONPATH=build/python python3 examples/noble_gas_mixtures.py
"""
import math

import ktc

K_B, U, ATM = 1.380649e-23, 1.66053906660e-27, 101325.0
TAU = 1e-10 * math.sqrt(U / K_B)               # s
P_REDUCED = ATM / (K_B / 1e-30)                # 1 atm in k_B·K/Å³
CM2_PER_S = 1e-16 / TAU                        # Å²/τ in cm²/s

# Hirschfelder, Curtiss & Bird (1954) Table I-A (from viscosity): σ in Å, ε/k in K.
HE = "lj:sigma=2.576,eps=10.22;m=4.0026"
AR = "lj:sigma=3.418,eps=124.0;m=39.948"


def diffusion_cm2_s(mix, T, x, order):
    r = ktc.mixture_transport(mix, T, x, order=order, rtol=1e-8, threads=2)
    n = P_REDUCED / T[0]
    return [(d / n * CM2_PER_S, e / n * CM2_PER_S) for d, e in zip(r.nD_He_Ar, r.nD_He_Ar_error)], r


def main():
    he_ar = ktc.mixture(["He=" + HE, "Ar=" + AR], rule="lorentz-berthelot")
    T = [200.0, 273.15, 293.15, 300.0, 400.0, 500.0, 673.0]
    print("He-Ar binary diffusion at 1 atm (cm^2/s), LJ + Lorentz-Berthelot")
    print("   T/K   order 1   order 2   converged (order, error)     x_He = 0.999 (trace Ar), converged")
    for t in T:
        first, _ = diffusion_cm2_s(he_ar, [t], [0.5, 0.5], 1)
        second, _ = diffusion_cm2_s(he_ar, [t], [0.5, 0.5], 2)
        conv, r = diffusion_cm2_s(he_ar, [t], [0.5, 0.5], "converged")
        trace, rt = diffusion_cm2_s(he_ar, [t], [0.999, 0.001], "converged")
        print(f"{t:7.2f}  {first[0][0]:.5f}   {second[0][0]:.5f}   {conv[0][0]:.5f} ({r.nD_order[0]}, {conv[0][1]:.1e})"
              f"        {trace[0][0]:.5f} ({rt.nD_order[0]})")
    r = ktc.mixture_transport(he_ar, [300.0], [[0.5, 0.5]], order="converged", rtol=1e-8, threads=2)
    print(f"He-Ar alphaT_He_Ar at 300 K, x = 0.5 (< 0: He to the hot side, Ar to the cold): {r.alphaT_He_Ar[0, 0]:.4f} "
          f"+- {r.alphaT_He_Ar_error[0, 0]:.1e} (order {r.kT_order[0, 0]})")
    # Isotopes: one potential, two masses.
    for name, spec, m1, m2, t in [("He3-He4", "lj:sigma=2.576,eps=10.22", 3.01603, 4.00260, 313.0),
                                   ("Ne20-Ne22", "lj:sigma=2.789,eps=35.7", 19.99244, 21.99139, 310.0)]:
        light, heavy = name.split("-")
        iso = ktc.mixture([(light, spec, m1), (heavy, spec, m2)], pairs={(light, heavy): spec})
        r = ktc.mixture_transport(iso, [t], [[0.5, 0.5]], order="converged", rtol=1e-8, threads=2)
        alpha = getattr(r, f"alphaT_{light}_{heavy}")[0, 0]
        print(f"{name} alpha_T of {heavy} relative to {light} at {t:.0f} K (> 0: {heavy} to the cold side): {-alpha:.4f} +- "
              f"{getattr(r, f'alphaT_{light}_{heavy}_error')[0, 0]:.1e} (order {r.kT_order[0, 0]})")


if __name__ == "__main__":
    main()
