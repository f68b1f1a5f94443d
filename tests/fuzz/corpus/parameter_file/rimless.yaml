model: rimless_wheel
gamma: 0.08
