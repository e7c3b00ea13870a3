"""Small-vibration modes of a bonded 2D structure of disks, from its linear stiffness.

Each disk has three degrees of freedom (u_x, u_y, theta). A spring between i and j, unit
vector n from i to j, tangent t = (-n_y, n_x), contact point at the lever arms l_i, l_j from
the centres (half the centre distance each for equal disks), stretches by
    delta_n = (u_j - u_i) . n
    delta_t = (u_j - u_i) . t - l_i theta_i - l_j theta_j
(the relative tangential motion of seed 000 Fig. 5 with the rotation terms), so it adds
k_n b_n b_n^T + k_s b_t b_t^T to the stiffness matrix. Masses: m, m and the disk's 1/2 m r^2.
The element springs act only in compression: the tangent stiffness at the gravity-loaded state
adds them on the pairs that the static deflection under gravity compresses.
"""
import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg


def stiffness(points, pairs, kn, ks):
    """Sparse 3N x 3N stiffness of springs on `pairs` (kn, ks: one value or one per pair)."""
    n_dof = 3 * len(points)
    i, j = pairs[:, 0], pairs[:, 1]
    delta = points[j, :2] - points[i, :2]
    length = np.linalg.norm(delta, axis=1)
    n = delta / length[:, None]
    t = np.c_[-n[:, 1], n[:, 0]]
    lever = 0.5 * length
    zero = np.zeros(len(pairs))
    dofs = np.c_[3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2]
    b_normal = np.c_[-n, zero, n, zero]
    b_tangent = np.c_[-t, -lever, t, -lever]
    kn = np.broadcast_to(kn, (len(pairs),))
    ks = np.broadcast_to(ks, (len(pairs),))
    blocks = (kn[:, None, None] * b_normal[:, :, None] * b_normal[:, None, :]
              + ks[:, None, None] * b_tangent[:, :, None] * b_tangent[:, None, :])
    rows = np.repeat(dofs[:, :, None], 6, axis=2)
    cols = np.repeat(dofs[:, None, :], 6, axis=1)
    return sparse.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(n_dof, n_dof))


def masses(mass, radius):
    """Diagonal of the mass matrix: m, m, 1/2 m r^2 per disk."""
    mass = np.asarray(mass, dtype=float)
    radius = np.broadcast_to(np.asarray(radius, dtype=float), mass.shape)
    return np.c_[mass, mass, 0.5 * mass * radius ** 2].ravel()


class Structure:
    """The free degrees of freedom of a 2D bonded structure: points (N, 3), pore-spring pairs
    with their kn, ks, element-spring kn_e, ks_e, masses and radii, `fixed` a mask of disks
    held in place."""

    def __init__(self, points, pairs, kn, ks, kn_element, ks_element, mass, radius, fixed):
        self.points, self.pairs = points, pairs
        self.free = np.repeat(~np.asarray(fixed), 3)
        self.m = masses(mass, radius)[self.free]
        pore = stiffness(points, pairs, kn, ks)
        gravity_load = np.zeros(3 * len(points))
        gravity_load[1::3] = -np.asarray(mass) * 9.80665
        u = np.zeros(3 * len(points))
        reduced = self._reduce(pore)
        # a whisker on the diagonal keeps the solve defined where pore springs alone leave a
        # mechanism (a disk rolling on a single spring); it does not change which pairs compress
        regular = reduced + sparse.diags(1e-9 * reduced.diagonal().mean() * np.ones(reduced.shape[0]))
        u[self.free] = sparse_linalg.spsolve(regular.tocsc(), gravity_load[self.free])
        compressed = self.normal_stretch(u) < 0.0
        element = stiffness(points, pairs[compressed], kn_element, ks_element)
        self.k = self._reduce(pore + element).tocsc()
        self.compressed = compressed

    def _reduce(self, matrix):
        return matrix[self.free][:, self.free]

    def normal_stretch(self, u):
        i, j = self.pairs[:, 0], self.pairs[:, 1]
        delta = self.points[j, :2] - self.points[i, :2]
        n = delta / np.linalg.norm(delta, axis=1)[:, None]
        du = u.reshape(-1, 3)[j, :2] - u.reshape(-1, 3)[i, :2]
        return np.sum(du * n, axis=1)

    def static_displacement(self, load):
        """Displacements (3N: u_x, u_y, theta per disk; zero for the held ones) under `load`
        (forces and moments, 3N)."""
        u = np.zeros(len(self.free))
        u[self.free] = sparse_linalg.spsolve(self.k, np.asarray(load)[self.free])
        return u

    def lowest_modes(self, count):
        """(frequencies in Hz, mode shapes as columns over the free dofs), lowest first."""
        count = min(count, len(self.m) - 2)
        scale = 1.0 / np.sqrt(self.m)
        a = sparse.diags(scale) @ self.k @ sparse.diags(scale)
        values, vectors = sparse_linalg.eigsh(a.tocsc(), k=count, sigma=0.0, which="LM")
        order = np.argsort(values)
        omega = np.sqrt(np.maximum(values[order], 0.0))
        return omega / (2.0 * np.pi), vectors[:, order] * scale[:, None]

    def first_sway_frequency(self, count=8):
        """The lowest mode whose kinetic energy is mostly horizontal (Hz)."""
        frequencies, shapes = self.lowest_modes(count)
        for f, shape in zip(frequencies, shapes.T):
            energy = self.m * shape ** 2
            free_axes = np.tile([0, 1, 2], len(self.m) // 3)
            if energy[free_axes == 0].sum() > energy[free_axes == 1].sum():
                return float(f)
        raise ValueError(f"no sway mode among the lowest {count}")

    def highest_frequency(self):
        """omega_max / 2 pi (Hz): 2 / omega_max is the leapfrog stability limit of the time step."""
        scale = 1.0 / np.sqrt(self.m)
        a = sparse.diags(scale) @ self.k @ sparse.diags(scale)
        value = sparse_linalg.eigsh(a.tocsc(), k=1, which="LA", return_eigenvectors=False)[0]
        return float(np.sqrt(value) / (2.0 * np.pi))
