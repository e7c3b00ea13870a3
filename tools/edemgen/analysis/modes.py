"""Small-vibration modes of a bonded structure of disks (2D) or spheres (3D), from its linear
stiffness.

Each disk has three degrees of freedom (u_x, u_y, theta), each sphere six (stiffness()). A spring between i and j, unit
vector n from i to j, tangent t = (-n_y, n_x), contact point at the lever arms l_i, l_j from
the centres (half the centre distance each for equal disks), stretches by
    delta_n = (u_j - u_i) . n
    delta_t = (u_j - u_i) . t - l_i theta_i - l_j theta_j
(the relative tangential motion of Fig. 5 of "Three dimensional extended distinct element
method applied to bridge collapse analysis" with the rotation terms), so it adds
k_n b_n b_n^T + k_s b_t b_t^T to the stiffness matrix. Masses: m, m and the disk's 1/2 m r^2.
The element springs act only in compression: the tangent stiffness at the gravity-loaded state
adds them on the pairs that the static deflection under gravity compresses.
"""
import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg


def dofs_per_element(dim):
    return 3 if dim == 2 else 6


def stiffness(points, pairs, kn, ks, dim=2):
    """Sparse stiffness of springs on `pairs` (kn, ks: one value or one per pair): 3 dofs per
    disk in 2D (module doc), 6 per sphere in 3D (u, theta), where the tangential stretch is
    P_t (u_j - u_i) + n x (l_i theta_i + l_j theta_j), P_t = 1 - n n^T: the contact point of
    i moves by theta_i x (l_i n), that of j by theta_j x (-l_j n) (2D: the z-rotation case)."""
    per = dofs_per_element(dim)
    i, j = pairs[:, 0], pairs[:, 1]
    delta = points[j, :dim] - points[i, :dim]
    length = np.linalg.norm(delta, axis=1)
    n = delta / length[:, None]
    lever = 0.5 * length
    npairs = len(pairs)
    if dim == 2:
        t = np.c_[-n[:, 1], n[:, 0]]
        zero = np.zeros(npairs)
        b_normal = np.c_[-n, zero, n, zero][:, None, :]
        b_tangent = np.c_[-t, -lever, t, -lever][:, None, :]
    else:
        eye = np.broadcast_to(np.eye(3), (npairs, 3, 3))
        projector = eye - n[:, :, None] * n[:, None, :]
        cross = np.zeros((npairs, 3, 3))          # cross @ theta = n x theta
        cross[:, 0, 1], cross[:, 0, 2] = -n[:, 2], n[:, 1]
        cross[:, 1, 0], cross[:, 1, 2] = n[:, 2], -n[:, 0]
        cross[:, 2, 0], cross[:, 2, 1] = -n[:, 1], n[:, 0]
        arm = lever[:, None, None] * cross
        zero3 = np.zeros((npairs, 1, 3))
        b_normal = np.concatenate([-n[:, None, :], zero3, n[:, None, :], zero3], axis=2)
        b_tangent = np.concatenate([-projector, arm, projector, arm], axis=2)
    dofs = np.c_[per * i[:, None] + np.arange(per), per * j[:, None] + np.arange(per)]
    kn = np.broadcast_to(kn, (npairs,))
    ks = np.broadcast_to(ks, (npairs,))
    blocks = (kn[:, None, None] * np.einsum("pki,pkj->pij", b_normal, b_normal)
              + ks[:, None, None] * np.einsum("pki,pkj->pij", b_tangent, b_tangent))
    size = 2 * per
    rows = np.repeat(dofs[:, :, None], size, axis=2)
    cols = np.repeat(dofs[:, None, :], size, axis=1)
    n_dof = per * len(points)
    return sparse.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(n_dof, n_dof))


def masses(mass, radius, dim=2):
    """Diagonal of the mass matrix: m and 1/2 m r^2 per disk, m and 2/5 m r^2 per sphere."""
    mass = np.asarray(mass, dtype=float)
    radius = np.broadcast_to(np.asarray(radius, dtype=float), mass.shape)
    if dim == 2:
        return np.c_[mass, mass, 0.5 * mass * radius ** 2].ravel()
    inertia = 0.4 * mass * radius ** 2
    return np.c_[mass, mass, mass, inertia, inertia, inertia].ravel()


class Structure:
    """The free degrees of freedom of a 2D bonded structure: points (N, 3), pore-spring pairs
    with their kn, ks, element-spring kn_e, ks_e, masses and radii, `fixed` a mask of disks
    held in place."""

    def __init__(self, points, pairs, kn, ks, kn_element, ks_element, mass, radius, fixed, dim=2):
        self.points, self.pairs, self.dim = points, pairs, dim
        self.per = per = dofs_per_element(dim)
        self.free = np.repeat(~np.asarray(fixed), per)
        self.m = masses(mass, radius, dim)[self.free]
        pore = stiffness(points, pairs, kn, ks, dim)
        gravity_load = np.zeros(per * len(points))
        gravity_load[dim - 1::per] = -np.asarray(mass) * 9.80665       # y in 2D, z in 3D
        u = np.zeros(per * len(points))
        reduced = self._reduce(pore)
        # a whisker on the diagonal keeps the solve defined where pore springs alone leave a
        # mechanism (a disk rolling on a single spring); it does not change which pairs compress
        regular = reduced + sparse.diags(1e-9 * reduced.diagonal().mean() * np.ones(reduced.shape[0]))
        u[self.free] = sparse_linalg.spsolve(regular.tocsc(), gravity_load[self.free])
        compressed = self.normal_stretch(u) < 0.0
        element = stiffness(points, pairs[compressed], kn_element, ks_element, dim)
        self.k = self._reduce(pore + element).tocsc()
        self.compressed = compressed

    def _reduce(self, matrix):
        return matrix[self.free][:, self.free]

    def normal_stretch(self, u):
        i, j = self.pairs[:, 0], self.pairs[:, 1]
        dim = self.dim
        delta = self.points[j, :dim] - self.points[i, :dim]
        n = delta / np.linalg.norm(delta, axis=1)[:, None]
        du = u.reshape(-1, self.per)[j, :dim] - u.reshape(-1, self.per)[i, :dim]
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
            axes = np.tile(np.arange(self.per), len(self.m) // self.per)
            horizontal = energy[axes < self.dim - 1].sum()
            if horizontal > energy[axes == self.dim - 1].sum():
                return float(f)
        raise ValueError(f"no sway mode among the lowest {count}")

    def highest_frequency(self):
        """omega_max / 2 pi (Hz): 2 / omega_max is the leapfrog stability limit of the time step."""
        scale = 1.0 / np.sqrt(self.m)
        a = sparse.diags(scale) @ self.k @ sparse.diags(scale)
        value = sparse_linalg.eigsh(a.tocsc(), k=1, which="LA", return_eigenvectors=False)[0]
        return float(np.sqrt(value) / (2.0 * np.pi))
