&a m: *a
