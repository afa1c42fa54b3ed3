# Helpers shared by all the workflow files: output paths built from the config.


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
