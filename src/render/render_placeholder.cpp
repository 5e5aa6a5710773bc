// placeholder until rendering lands
