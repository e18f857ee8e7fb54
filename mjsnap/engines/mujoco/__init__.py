"""The MuJoCo engine: numerics, the MJCF builder, contact measurement and the loading loop."""
