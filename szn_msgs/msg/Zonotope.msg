# A 2-D zonotope Z = { c + G * beta : ||beta||_inf <= 1 } (paper Sec. V-C).
# Expressed in the frame of the enclosing message's header (normally "world").
# Generator layout: G is 2 x n_generators, stored column-major, one generator after another:
#   generators = [g0_x, g0_y, g1_x, g1_y, ...]; numpy: G = np.reshape(generators, (-1, 2)).T
# A zero-length generator is allowed (a degenerate zonotope) and adds nothing to the set.

float64[2] center  # center c = [x, y] [m]
float64[] generators  # generator matrix G, column-major (length 2 * n_generators) [m]
