"""Camera and rays: VTK's camera and the volume's placement as float64 matrices.

Owns the index-to-world matrix (image origin, spacing, direction, vtkVolume matrix),
one ray per pixel centre unprojected through the inverse composite projection, and
the conversion of z-buffer depths to distances along those rays. Knows vtkCamera,
vtkRenderer and vtkImageData geometry only: no transfer functions, no sampling, no
compositing, no rendering (it never renders a window) and nothing of the mapper.
"""
import numpy as np


def _vtk_mat(m):
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)], dtype=float)


def index_to_world_matrix(image, volume=None):
    """4x4 matrix taking VTK structured indices (i, j, k) to world coordinates.

    Indices are absolute (as in the extent, which need not start at 0): point (i,j,k)
    sits at origin + D (spacing * ijk), D the image's direction matrix, then the
    vtkVolume's matrix (position, orientation, scale, origin, user matrix) applies.
    """
    m = np.eye(4)
    spacing = np.array(image.GetSpacing(), dtype=float)
    direction = np.eye(3)
    if hasattr(image, "GetDirectionMatrix"):
        d = image.GetDirectionMatrix()
        direction = np.array([[d.GetElement(i, j) for j in range(3)] for i in range(3)])
    m[:3, :3] = direction * spacing[None, :]
    m[:3, 3] = image.GetOrigin()
    if volume is not None:
        m = _vtk_mat(volume.GetMatrix()) @ m
    return m


def camera_rays(renderer, width=None, height=None):
    """Rays through the pixel centres of the renderer's viewport.

    Returns (origins, directions, lengths, ndc_to_world) with origins on the near
    plane (H, W, 3), unit directions (H, W, 3), the distance to the far plane
    (H, W), and the inverse composite projection; row 0 is the top row.
    """
    if width is None or height is None:
        width, height = renderer.GetSize()
    aspect = renderer.GetTiledAspectRatio() if hasattr(renderer, "GetTiledAspectRatio") \
        else width / float(height)
    cam = renderer.GetActiveCamera()
    comp = _vtk_mat(cam.GetCompositeProjectionTransformMatrix(aspect, -1, 1))
    inv = np.linalg.inv(comp)
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 2.0 * (np.arange(height)[::-1] + 0.5) / height - 1.0  # top row first
    X, Y = np.meshgrid(x, y)
    ones = np.ones_like(X)

    def unproject(z):
        p = np.stack([X, Y, z * ones, ones], axis=-1) @ inv.T
        return p[..., :3] / p[..., 3:4]

    near, far = unproject(-1.0), unproject(1.0)
    d = far - near
    length = np.linalg.norm(d, axis=-1)
    return near, d / length[..., None], length, inv


def _depth_to_distance(zbuffer, origins, inv, width, height):
    """World distance from the near-plane origin to the z-buffer depth per pixel."""
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 2.0 * (np.arange(height)[::-1] + 0.5) / height - 1.0
    X, Y = np.meshgrid(x, y)
    z = 2.0 * np.asarray(zbuffer, dtype=float) - 1.0
    p = np.stack([X, Y, z, np.ones_like(X)], axis=-1) @ inv.T
    p = p[..., :3] / p[..., 3:4]
    return np.linalg.norm(p - origins, axis=-1)
