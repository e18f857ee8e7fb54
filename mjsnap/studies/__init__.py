"""Studies: the paper's figures and claims, reproduced with simulations."""
