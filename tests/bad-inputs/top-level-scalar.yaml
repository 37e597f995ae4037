just a scalar
