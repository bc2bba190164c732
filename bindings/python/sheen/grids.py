"""Test grids with analytic geometry, as keyword arguments for Shader.shade:
P, N, Ng, I (from the eye at the origin), dPdu, dPdv, s, t, u, v, du, dv."""
import numpy as np

__all__ = ["plane", "sphere"]


def _uv(nu, nv):
    u, v = np.meshgrid(np.linspace(0, 1, nu, dtype=np.float64), np.linspace(0, 1, nv, dtype=np.float64))
    return u, v


def _pack(P, N, dPdu, dPdv, u, v, nu, nv):
    f = np.float32
    return dict(P=P.astype(f), N=N.astype(f), Ng=N.astype(f), I=P.astype(f), dPdu=dPdu.astype(f),
                dPdv=dPdv.astype(f), u=u.astype(f), v=v.astype(f), s=u.astype(f), t=v.astype(f),
                du=f(1 / max(nu - 1, 1)), dv=f(1 / max(nv - 1, 1)))


def plane(nu, nv, z=1.0):
    """The unit square u, v in [0, 1] at depth z, facing the eye: P = (u, v, z), N = (0, 0, -1)."""
    u, v = _uv(nu, nv)
    P = np.stack([u, v, np.full_like(u, z)], axis=-1)
    N = np.broadcast_to([0.0, 0.0, -1.0], P.shape)
    dPdu = np.broadcast_to([1.0, 0.0, 0.0], P.shape)
    dPdv = np.broadcast_to([0.0, 1.0, 0.0], P.shape)
    return _pack(P, N, dPdu, dPdv, u, v, nu, nv)


def sphere(nu, nv, radius=1.0, center=(0.0, 0.0, 3.0)):
    """A sphere as RI's Sphere primitive parametrizes it (phi = 2 pi u around z,
    theta from -pi/2 to pi/2 with v), centred at `center`: N is the outward
    normal dPdu x dPdv, of length |dPdu||dPdv|, so 0 at the poles (v = 0
    and 1), where dPdu is 0, as on RI's sphere."""
    u, v = _uv(nu, nv)
    phi, theta = 2 * np.pi * u, np.pi * (v - 0.5)
    c = np.asarray(center, dtype=np.float64)
    dirs = np.stack([np.cos(theta) * np.cos(phi), np.cos(theta) * np.sin(phi), np.sin(theta)], axis=-1)
    P = c + radius * dirs
    dPdu = radius * 2 * np.pi * np.stack([-np.cos(theta) * np.sin(phi), np.cos(theta) * np.cos(phi),
                                          np.zeros_like(u)], axis=-1)
    dPdv = radius * np.pi * np.stack([-np.sin(theta) * np.cos(phi), -np.sin(theta) * np.sin(phi),
                                      np.cos(theta)], axis=-1)
    N = np.cross(dPdu, dPdv)
    return _pack(P, N, dPdu, dPdv, u, v, nu, nv)
