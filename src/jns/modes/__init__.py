"""The periodic packing's own linear response: damped modes (QEP) and spectral line widths."""
