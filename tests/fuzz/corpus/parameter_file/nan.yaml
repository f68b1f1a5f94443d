m: .nan
