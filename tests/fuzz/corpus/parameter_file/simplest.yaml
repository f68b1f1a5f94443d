model: simplest_walker
gamma: 0.009
