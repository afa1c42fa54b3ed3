"""Driven waves in a channel: protocol, channel, the two solvers (LAMMPS, frequency domain), DFT, fits."""
