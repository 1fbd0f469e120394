"""Float64 CPU reference for the emission-absorption volume rendering model.

``preintegration.reference`` (needs numpy and scipy) is the yardstick of the project's
quality tests, benchmarks and demo; the tests import it as ``preint_reference``, an
alias of this very module. Typical use::

    from preintegration import reference as R
    scene = R.standard_scene("rotated", "sharp")
    ref = R.reference_for(scene)                    # (H, W, 3) float RGB in [0, 1]
    img, ms = R.render_with(my_mapper_factory, scene)
    print(R.psnr(img, ref))

It
integrates the optical model of ``DESIGN.md`` section 1 along one ray per pixel
centre, independently of OpenGL:

* extinction per unit length   tau(s) = -ln(1 - min(alpha_u(s), 1 - eps)) / u,
  with alpha_u the property's scalar opacity and u its ScalarOpacityUnitDistance
  (world units);
* emission c(s) tau(s), premultiplied colour, front-to-back "over" compositing,
  the result composited over the renderer's background (or a given image);
* rays from VTK's own camera: the inverse of
  ``camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1)`` unprojects each
  pixel centre at NDC z = -1 (near plane, where the ray starts, so a camera inside
  the volume works) and z = +1 (far plane);
* the volume's box is VTK's point-data box (first to last point centre, in index
  space ``[extent_min, extent_max]``), placed in the world by the image's origin,
  spacing, direction matrix and extent and by the vtkVolume's matrix (position,
  orientation, scale, origin, user matrix);
* trilinear scalars (``scipy.ndimage.map_coordinates``, order 1) at steps of at
  most ``step`` voxels (default 1/16) along each ray;
* transfer functions evaluated as VTK evaluates them: ``GetTable`` of the
  vtkPiecewiseFunction / vtkColorTransferFunction at 65537 values over the data's
  scalar range. Between two consecutive samples the scalar is taken as linear, and
  the sub-slab is integrated through the cumulative integrals T(s) = int tau ds
  and K(s) = int c tau ds of that table, so a narrow opacity spike between two
  samples is neither missed nor over-weighted: each sub-slab's opacity is exact
  for that linear scalar; only its colour is the tau-weighted mean colour, without
  the attenuation inside the sub-slab (a second-order error at 1/16 voxel);
* VTK 9.1's vtkColorTransferFunction::GetTable returns black for an entry exactly
  at the first node when the table starts below it: those entries use GetColor;
* optional opaque geometry: a z-buffer (window depth in [0, 1]) ends each ray at
  the surface, and a background image supplies the surface's colour;
* shading (``prop.GetShade(0)``) and gradient opacity (a stored, enabled function of
  component 0) as VTK 9.1's GPU ray caster computes them per sample, in the limit of
  a vanishing sample distance: VTK's gradients (n/(n-1)-voxel central differences),
  G(|grad|) on the extinction, the per-sample clamp of the lit colour, the renderer's
  lights; ``lighting="corrected"`` (default, correct Blinn-Phong in eye space) or
  ``"vtk91"`` (VTK 9.1's formulas, mistakes included) for light sets other than the
  automatic headlight, which is VTK 9.1's in both (gradients.py, shading.py,
  shaded.py; scenes in shaded_scenes.py). Shaded use::

      scene = R.shaded_scene("lightkit", "sharp")      # ShadeOn, a vtkLightKit
      ref = R.reference_for(scene)                      # lighting="corrected"
      ref91 = R.reference_for(scene, lighting="vtk91")  # what VTK 9.1 renders

Conventions: float images are RGB in [0, 1], uint8 images in 0..255; every image
is H x W x 3 with row 0 at the TOP (as written to PNG), which is what
:func:`grab_rgb` returns too.

How it compares with VTK's vtkGPUVolumeRayCastMapper (9.1), measured in
``Testing/Python/TestReferenceVsGPURayCast.py`` (see README "Measuring quality"):
VTK's ray caster is a right-endpoint Riemann sum of the same model (first sample
one step after the entry point, the last partial step dropped, each sample's
opacity corrected as 1 - (1 - alpha_u)^(d/u)), so it converges to this reference as
its sample distance shrinks. Known VTK deviations, kept out of the reference:

* its 1D colour/opacity textures hold ``GetTable(lo, hi, W)`` (W = max(1024, next
  power of two of EstimateMinNumberOfSamples)) but are read with the texel-centre
  convention, so the transfer functions it applies are stretched by W/(W-1) about
  the middle of the scalar range (a shift of up to half a table entry);
* it stops a ray when its opacity exceeds 254/255 (early ray termination);
* its step is ``SampleDistance`` in the dataset's coordinates, before the
  vtkVolume's matrix: for a vtkVolume with a scale k it therefore behaves as if
  ScalarOpacityUnitDistance were k*u (this reference uses world units).
"""

# The package only gathers its modules, split by job (each says what it owns):
#   transfer.py  classification: transfer-function tables and their integrals
#   camera.py    VTK's camera and the volume's placement: rays, index-to-world
#   integrate.py render_reference, the integrator
#   gradients.py VTK 9.1's gradients and the gradient-opacity table
#   shading.py   the renderer's lights and the lighting models ("corrected", "vtk91")
#   shaded.py    the integrator's body with shading and gradient opacity
#   shaded_scenes.py SHADED_SCENES and shaded_scene (lights, gradient opacity, poses)
#   images.py    frame and depth grabs, to_uint8, PSNR, SSIM, PNG input and output
#   volumes.py   synthetic volumes (phantom, wavelet) and transfer functions
#   harness.py   scenes, mapper factories, renders and quality rows
#   scenes.py    STANDARD_SCENES and standard_scene
# Every name the single-file module had, private helpers included (the tests'
# preint_reference alias reaches them), is re-exported here (hence noqa: F401).
from .camera import _depth_to_distance, _vtk_mat, camera_rays, index_to_world_matrix  # noqa: F401
from .harness import (  # noqa: F401
    Scene, _world_bounds, format_table, geometry_layer, gpu_raycast_factory, make_scene,
    mapper_factory, quality_rows, reference_for, render_with)
from .gradients import (  # noqa: F401
    GradientOpacityTable, effective_gradient_opacity, gradient_magnitude, gradient_offsets,
    vtk_gradient)
from .images import _as255, grab_rgb, grab_zbuffer, psnr, read_png, save_png, ssim, to_uint8  # noqa: F401
from .integrate import DEFAULT_STEP, _image_scalars, render_reference  # noqa: F401
from .scenes import (  # noqa: F401
    STANDARD_SCENES, _phantom_props, _standard_scene, as_scalar_type, rt_sharp_property,
    rt_smooth_property, standard_scene)
from .shaded_scenes import (  # noqa: F401
    SHADE_COEFFICIENTS, SHADED_SCENES, add_light_kit, add_positional_lights,
    phantom_gradient_opacity, shade_property, shaded_scene)
from .shading import (LIGHTING_MODELS, Lighting, light_complexity, renderer_lights,  # noqa: F401
                      vtk_lighting_model)
from .transfer import (  # noqa: F401
    DEFAULT_EPSILON, DEFAULT_TF_SAMPLES, TransferTables, _vtk_texture_lookup)
from .volumes import (  # noqa: F401
    PHANTOM_LEVELS, _numpy_to_image, _property, phantom_sharp_property,
    phantom_smooth_property, phantom_top, phantom_volume, refine_vtk_tables,
    rt_analytic_uchar, rt_analytic_volume, sharp_property, smooth_property)

__all__ = [
    "DEFAULT_STEP", "DEFAULT_EPSILON", "TransferTables", "index_to_world_matrix",
    "camera_rays", "render_reference", "grab_rgb", "grab_zbuffer", "to_uint8",
    "psnr", "ssim", "phantom_volume", "rt_analytic_volume", "sharp_property",
    "smooth_property", "Scene", "make_scene", "gpu_raycast_factory", "mapper_factory",
    "standard_scene", "STANDARD_SCENES", "refine_vtk_tables", "as_scalar_type",
    "geometry_layer",
    "render_with", "reference_for", "quality_rows", "format_table", "read_png", "save_png",
    "LIGHTING_MODELS", "Lighting", "light_complexity", "renderer_lights", "vtk_lighting_model",
    "vtk_gradient",
    "gradient_offsets", "gradient_magnitude", "effective_gradient_opacity",
    "GradientOpacityTable", "SHADED_SCENES", "SHADE_COEFFICIENTS", "shaded_scene",
    "shade_property", "phantom_gradient_opacity", "add_light_kit", "add_positional_lights",
]
