"""The Social Zonotope Network: PPN and ESN, one definition for torch, numpy and CasADi."""
