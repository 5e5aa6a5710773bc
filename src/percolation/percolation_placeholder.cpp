// placeholder until percolation lands
