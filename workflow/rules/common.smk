# Helpers shared by all the workflow files: output paths built from the config.
import math



def fmt(value):
    """A config number as it appears in file names (shortest round-tripping form)."""
    return repr(float(value)) if isinstance(value, float) else str(value)


def packing_path(N, P_hat, seed):
    return f"results/packings/N{N}_P{fmt(P_hat)}_seed{seed}.nc"


PACKINGS = [
    packing_path(N, P_hat, seed)
    for N in config["packings"]["N"]
    for P_hat in config["packings"]["P_hat"]
    for seed in config["packings"]["seeds"]
]



# the software of every rule (see workflow/envs/jns.yaml; the default run uses .venv)
ENV = "../envs/jns.yaml"


def modes_path(N, P_hat, seed, gamma_hat, folder="results/modes"):
    return f"{folder}/N{N}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}.nc"


MODES = [
    modes_path(N, P_hat, seed, gamma_hat)
    for N in config["modes"]["N"]
    for P_hat in config["packings"]["P_hat"]
    for seed in config["modes"]["seeds"]
    for gamma_hat in config["modes"]["gamma_hat"]
]

# Fig. 3(b-e): modes with eigenvectors at the smallest N and gamma_hat, highest and lowest P_hat
PICTURE_RUN = {
    "N": min(config["modes"]["N"]),
    "seed": config["modes"]["seeds"][0],
    "gamma_hat": min(config["modes"]["gamma_hat"]),
}
PICTURE_PRESSURES = {"high": max(config["packings"]["P_hat"]), "low": min(config["packings"]["P_hat"])}


def wave_path(solver, polarization, N, P_hat, seed, gamma_hat, ratio):
    return (
        f"results/waves/{solver}/{polarization}/"
        f"N{N}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}_w{fmt(ratio)}.nc"
    )


WAVES = [
    wave_path(solver, polarization, N, P_hat, seed, gamma_hat, ratio)
    for solver in config["waves"]["solvers"]
    for polarization in config["waves"]["polarizations"]
    for N in config["waves"]["N"]
    for P_hat in config["waves"]["P_hat"]
    for seed in config["waves"]["seeds"]
    for gamma_hat in config["waves"]["gamma_hat"]
    for ratio in config["waves"]["omega_over_omega_c"]
]


def wave_omega_hat(wildcards):
    """omega_hat = ratio omega_c, omega_c = P_hat^(1/2) (the tile's target P_hat)."""
    return float(wildcards.ratio) * float(wildcards.P_hat) ** 0.5


def nearest(values, target):
    """The config value nearest ``target`` on a log scale."""
    return min(values, key=lambda value: abs(math.log(value / target)))


# the figures' solver: LAMMPS (the paper's) when it runs
FIGURE_SOLVER = "lammps" if "lammps" in config["waves"]["solvers"] else "frequency"
# Figs. 6-8 at P_hat near 0.02 and (7, 8) gamma_hat near 0.1, as in the paper; Figs. 7 and 8 at
# the highest ratio below omega_c and the lowest above, in the first N and seed
FIGURE_P_HAT = nearest(config["waves"]["P_hat"], 0.02)
RATIOS_BELOW = [r for r in config["waves"]["omega_over_omega_c"] if r < 1]
RATIOS_ABOVE = [r for r in config["waves"]["omega_over_omega_c"] if r > 1]
PARTICLE_RUNS = {
    polarization: [
        wave_path(FIGURE_SOLVER, polarization, config["waves"]["N"][0], FIGURE_P_HAT, config["waves"]["seeds"][0],
                  nearest(config["waves"]["gamma_hat"], 0.1), ratio)
        for ratio in ([max(RATIOS_BELOW)] if RATIOS_BELOW else []) + ([min(RATIOS_ABOVE)] if RATIOS_ABOVE else [])
    ]
    for polarization in config["waves"]["polarizations"]
}
