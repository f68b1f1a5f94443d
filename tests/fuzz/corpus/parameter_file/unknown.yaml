nosuch: 1
