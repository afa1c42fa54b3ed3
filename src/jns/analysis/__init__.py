"""From per-run files to results: cubes, scaling fits, the wave, mode and spectral analyses, claims."""
