"""mjshift: automated shapeshifting for function recovery in damaged soft robots, on MuJoCo."""
