"""Shading: the renderer's lights and the lighting models of the shaded reference.

Owns the light set of a vtkRenderer as VTK 9.1 sees it at render time (switched-on
lights, the automatic headlight a renderer creates when it has none, headlight and
camera-light geometry following the camera, VTK 9.1's light-complexity rule), and the
per-sample lighting terms: for each sample a colour factor A and an additive term S,
so that the lit colour is clamp(A * c + S, 0, 1) (c the transfer-function colour).

Models (``SHADING.md`` section 1; written from its formulas, not from VTK's code):

* the automatic headlight (VTK complexity 1), in "vtk91" and, with VTK 9.1, in
  "corrected": in dataset space L = H = V = normalize(camPos_ds - p_entry) per ray (not
  -DOP in parallel projection), n the normalised gradient in the index axes;
  rgb = ka c + kd max(n.L, 0) Cd c + ks (n.H)^p Cs; n = 0 gives ka c. With VTK 9.2 or
  later "corrected" takes the headlight of "vtk97" instead: the headlight is always the
  running VTK's (vtk_lighting_model), as the mapper's is the VTK's it is built against;
* ``"vtk91"`` for any other set: VTK 9.1's directional (complexity 2) and positional
  (complexity 3) formulas with their mistakes (in_textureToEye built from transposed
  matrices, the view vector of -g_dataPos, specular assigned instead of summed, the
  ambient term ka * sum(light ambient colours) not multiplied by c, propagation
  directions used as light vectors);
* ``"vtk97"``: what VTK 9.2 to 9.7 render (the model changed in 9.2; written from 9.7's
  vtkVolumeShaderComposer.h and validated against its ray caster): Phong, not
  Blinn-Phong. The headlight takes the gradient as pointing inside, d = n.(-L), and
  rgb = ka c + kd |d| Cd c + ks max(2 d^2 - 1, 0)^p Cs where lit (|d| two-sided, d > 0
  one-sided; 2 d^2 - 1 is R.V with V = L); other sets keep 9.1's normal transform and
  propagation directions but sum the specular of every light, R = 2 (n.L) n - L,
  R.(p / |p|) (p the sample in eye space, |.| for positional lights when two-sided),
  only where n.L > 0; ambient ka sum(Ca) without c, as 9.1;
* ``"corrected"`` (the default): Blinn-Phong in eye space, gradients transformed as
  normals (inverse transpose of the index-to-eye matrix), V towards the eye (+z in
  parallel projection), L towards each light, attenuation and spot cones for
  positional lights, diffuse and specular summed over the lights (specular only where
  n.L > 0), rgb = ka sum(Ca) c + kd sum(Cd max(n.L, 0)) c + ks sum(Cs (n.H)^p): the
  colour c is the material's ambient and diffuse colour (VTK 9.1 adds ka sum(Ca)
  without c; a vtkLightKit's ambient colours are 0, so both give no ambient there).

Two-sided lighting (the renderer's) takes |n.L| and |n.H|. Knows vtkRenderer, vtkCamera,
vtkLight, vtkVolumeProperty and the volume's placement matrices; knows nothing of
transfer-function tables, sampling, compositing, windows or the mapper.
"""
import numpy as np
import vtk

from .camera import _vtk_mat

#: The lighting models render_reference accepts.
LIGHTING_MODELS = ("corrected", "vtk91", "vtk97")


def vtk_lighting_model(version=None):
    """The model of the ray caster of VTK ``version`` (default: the running VTK), for
    lighting=: "vtk91" before 9.2, "vtk97" (9.2's formulas, validated on 9.7) since."""
    if version is None:
        version = vtk.vtkVersion.GetVTKVersion()
    major, minor = (int(x) for x in str(version).split(".")[:2])
    return "vtk91" if (major, minor) < (9, 2) else "vtk97"


def renderer_lights(renderer):
    """The renderer's lights as VTK renders them: (lights, created).

    A renderer with no light switched on and with AutomaticLightCreation appends a
    headlight when it renders (vtkOpenGLRenderer::UpdateLights, CreateLight); that
    light (a default vtkLight turned into a headlight) is appended to the returned
    list, without adding it to the renderer, and created is True.
    """
    lc = renderer.GetLights()
    lc.InitTraversal()
    lights = [lc.GetNextItem() for _ in range(lc.GetNumberOfItems())]
    if not any(lt.GetSwitch() > 0 for lt in lights) and renderer.GetAutomaticLightCreation():
        light = vtk.vtkLight()
        light.SetLightTypeToHeadlight()
        return lights + [light], True
    return lights, False


def light_complexity(lights):
    """VTK 9.1's light complexity (0 none on, 1 headlight, 2 directional, 3 positional).

    As vtkOpenGLGPUVolumeRayCastMapper::ReplaceShaderValues counts: the tests after
    the first switched-on light look at every light, switched on or not.
    """
    complexity, count = 0, 0
    for light in lights:
        if light.GetSwitch() > 0:
            count += 1
            complexity = max(complexity, 1)
        if complexity == 1 and (count > 1 or light.GetIntensity() != 1.0
                                or light.GetLightType() != vtk.VTK_LIGHT_TYPE_HEADLIGHT):
            complexity = 2
        if complexity < 3 and light.GetPositional():
            return 3
    return complexity


def _light_world(light, camera):
    """World (position, focal point) of a light at render time."""
    if light.GetLightType() == vtk.VTK_LIGHT_TYPE_HEADLIGHT:
        return np.array(camera.GetPosition()), np.array(camera.GetFocalPoint())
    if light.GetLightType() == vtk.VTK_LIGHT_TYPE_CAMERA_LIGHT:
        t = _vtk_mat(camera.GetCameraLightTransformMatrix())
        p = t @ np.append(light.GetPosition(), 1.0)
        f = t @ np.append(light.GetFocalPoint(), 1.0)
        return p[:3] / p[3], f[:3] / f[3]
    return np.array(light.GetTransformedPosition()), np.array(light.GetTransformedFocalPoint())


def _normalize(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def _dot(a, b, two_sided):
    d = np.einsum("ij,ij->i", a, b) if b.ndim == 2 else a @ b
    return np.abs(d) if two_sided else d


class Lighting:
    """The lighting of one render: light set, model and the volume's frames.

    renderer, volume, image, prop: the scene (prop: component 0's Ambient, Diffuse,
    Specular, SpecularPower). lights: a list of vtkLight overriding the renderer's.
    model: "corrected" or "vtk91" (see the module docstring).
    """

    def __init__(self, renderer, volume, image, prop, model="corrected", lights=None):
        if model not in LIGHTING_MODELS:
            raise ValueError("lighting must be one of %s, not %r" % (LIGHTING_MODELS, model))
        self.model = model
        # The automatic headlight: the model's own, or for "corrected" the running VTK's.
        self.headlight_model = vtk_lighting_model() if model == "corrected" else model
        if lights is None:
            lights, _ = renderer_lights(renderer)
        self.complexity = light_complexity(lights)
        self.on = [lt for lt in lights if lt.GetSwitch() > 0]
        self.ka, self.kd = prop.GetAmbient(0), prop.GetDiffuse(0)
        self.ks, self.power = prop.GetSpecular(0), prop.GetSpecularPower(0)
        self.two_sided = bool(renderer.GetTwoSidedLighting())
        cam = renderer.GetActiveCamera()
        self.camera = cam
        self.parallel = bool(cam.GetParallelProjection())
        self.view = _vtk_mat(cam.GetViewTransformMatrix())
        self.volm = _vtk_mat(volume.GetMatrix())
        self.cam_pos = np.array(cam.GetPosition())
        d = image.GetDirectionMatrix()
        direction = np.array([[d.GetElement(i, j) for j in range(3)] for i in range(3)])
        ext = np.array(image.GetExtent(), dtype=float)
        self.ext_min = ext[0::2]
        self.dims = ext[1::2] - ext[0::2] + 1.0
        spacing = np.array(image.GetSpacing(), dtype=float)
        origin = np.array(image.GetOrigin(), dtype=float)
        # Index (absolute) to dataset: origin + D (spacing * i).
        self.i2d = np.eye(4)
        self.i2d[:3, :3] = direction * spacing[None, :]
        self.i2d[:3, 3] = origin
        # Texture (texel-centred [0, 1]) to dataset, VTK's in_textureDatasetMatrix.
        self.t2d = np.eye(4)
        self.t2d[:3, :3] = direction * (spacing * (self.dims - 1.0))[None, :]
        self.t2d[:3, 3] = origin + direction @ (spacing * self.ext_min)
        # Gradient (index axes, divided by spacing) to eye space.
        d2e = self.view[:3, :3] @ self.volm[:3, :3] @ direction
        self.normal_eye = np.linalg.inv(d2e).T  # corrected: normals transform so
        self.normal_eye_vtk91 = (self.t2d[:3, :3].T @ self.volm[:3, :3].T
                                 @ self.view[:3, :3])
        self._lights_eye()

    def _lights_eye(self):
        """Eye-space propagation directions and positions, colours times intensity."""
        cam_rot = np.linalg.inv(self.view[:3, :3]).T  # vtkTransform::TransformNormal
        rows = []
        for lt in self.on:
            pos, fp = _light_world(lt, self.camera)
            ld = cam_rot @ _normalize(fp - pos)
            rows.append({
                "ld": _normalize(ld), "pos": (self.view @ np.append(pos, 1.0))[:3],
                "amb": np.array(lt.GetAmbientColor()) * lt.GetIntensity(),
                "dif": np.array(lt.GetDiffuseColor()) * lt.GetIntensity(),
                "spe": np.array(lt.GetSpecularColor()) * lt.GetIntensity(),
                "positional": bool(lt.GetPositional()),
                "atten": np.array(lt.GetAttenuationValues(), dtype=float),
                "cone": float(lt.GetConeAngle()), "exponent": float(lt.GetExponent())})
        self.lights = rows

    def headlight_vectors(self, entry_world):
        """Per-ray L = H = V of the headlight: normalize(camPos_ds - p_entry_ds), (r, 3)."""
        inv = np.linalg.inv(self.volm)
        eye = inv[:3, :3] @ self.cam_pos + inv[:3, 3]
        p = entry_world @ inv[:3, :3].T + inv[:3, 3]
        return _normalize(eye - p)

    def terms(self, grad, index, ray_l=None):
        """(A, S), each (m, 3): lit colour = clamp(A c + S, 0, 1) per sample.

        grad  : (m, 3) vtk_gradient values (index axes, divided by spacing).
        index : (m, 3) absolute index positions (x, y, z) of the samples.
        ray_l : (m, 3) the headlight vector of each sample's ray (complexity 1).
        """
        m = len(grad)
        if self.complexity == 0:
            return np.zeros((m, 3)), np.zeros((m, 3))
        if self.complexity == 1:
            return self._headlight(grad, ray_l)
        if self.model == "vtk91":
            return self._vtk91(grad, index)
        if self.model == "vtk97":
            return self._vtk97(grad, index)
        return self._corrected(grad, index)

    def _headlight(self, grad, ray_l):
        lt = self.lights[0]
        n = _normalize(grad)
        if self.headlight_model == "vtk97":
            d = -np.einsum("ij,ij->i", n, ray_l)  # the gradient taken as pointing inside
            nl = np.abs(d) if self.two_sided else d
            lit = nl > 0
            rv = np.maximum(2.0 * d * d - 1.0, 0.0)  # R.V, R the reflection of -L, V = L
            a = self.ka + self.kd * np.where(lit, nl, 0.0)[:, None] * lt["dif"][None, :]
            s = self.ks * np.where(lit, rv ** self.power, 0.0)[:, None] * lt["spe"][None, :]
            return a, s
        nl = _dot(n, ray_l, self.two_sided)
        nh = np.maximum(nl, 0.0)  # H = L; one-sided n.H < 0 is pow(negative) in GLSL
        a = self.ka + self.kd * np.maximum(nl, 0.0)[:, None] * lt["dif"][None, :]
        s = self.ks * (nh ** self.power)[:, None] * lt["spe"][None, :]
        return a, s

    def _texture_coords(self, index):
        return (index - self.ext_min[None, :] + 0.5) / self.dims[None, :]

    def _eye_points(self, index, tex_sign=None):
        """Eye-space points: of the samples, or (vtk91) of T2D (sign * t, 1)."""
        if tex_sign is None:
            h = np.c_[index, np.ones(len(index))] @ self.i2d.T
        else:
            h = np.c_[tex_sign * self._texture_coords(index), np.ones(len(index))] @ self.t2d.T
        e = h @ (self.view @ self.volm).T
        return e[:, :3] / e[:, 3:4]

    def _vtk91(self, grad, index):
        m = len(grad)
        n = _normalize(grad @ self.normal_eye_vtk91.T)
        amb, dif, spe = np.zeros(3), np.zeros((m, 3)), np.zeros((m, 3))
        if self.complexity == 2:
            v = _normalize(self._eye_points(index, -1.0))
            for lt in self.lights:
                nh = _dot(n, _normalize(lt["ld"][None, :] + v), self.two_sided)
                nl = _dot(n, lt["ld"], self.two_sided)
                dif += np.maximum(nl, 0.0)[:, None] * lt["dif"][None, :]
                hit = nh > 0
                spe[hit] = (nh[hit] ** self.power)[:, None] * lt["spe"][None, :]  # assigned
                amb = amb + lt["amb"]
        else:
            p = self._eye_points(index, 1.0)
            v = _normalize(-p)
            for lt in self.lights:
                vld, att = self._light_vector_vtk91(lt, p)
                nl = _dot(n, vld, self.two_sided)
                dif += np.maximum(att * nl, 0.0)[:, None] * lt["dif"][None, :] * (nl > 0)[:, None]
                nh = _dot(n, _normalize(vld + v), self.two_sided)
                pw = np.where(nh > 0, np.maximum(nh, 0.0) ** self.power, 0.0)
                spe += (att * pw)[:, None] * lt["spe"][None, :]
                amb = amb + lt["amb"]
        return self.kd * dif, self.ka * amb[None, :] + self.ks * spe

    def _vtk97(self, grad, index):
        m = len(grad)
        n = _normalize(grad @ self.normal_eye_vtk91.T)  # the same in_textureToEye as 9.1
        p = self._eye_points(index, 1.0)
        to_p = _normalize(p)  # -viewDirection
        amb, dif, spe = np.zeros(3), np.zeros((m, 3)), np.zeros((m, 3))
        for lt in self.lights:
            vld, att = self._light_vector_vtk91(lt, p)
            nl = _dot(n, vld, self.two_sided)
            lit = nl > 0
            dif += np.where(lit, np.maximum(att * nl, 0.0), 0.0)[:, None] * lt["dif"][None, :]
            r = _normalize(2.0 * nl[:, None] * n - vld)
            rv = _dot(to_p, r, self.two_sided and lt["positional"])
            pw = np.where(lit & (rv > 0), np.maximum(rv, 0.0) ** self.power, 0.0)
            spe += (att * pw)[:, None] * lt["spe"][None, :]
            amb = amb + lt["amb"]
        return self.kd * dif, self.ka * amb[None, :] + self.ks * spe

    @staticmethod
    def _light_vector_vtk91(lt, p):
        m = len(p)
        if not lt["positional"]:
            return np.broadcast_to(lt["ld"], (m, 3)), np.ones(m)
        vld = p - lt["pos"][None, :]
        dist = np.linalg.norm(vld, axis=1)
        vld = _normalize(vld)
        a = lt["atten"]
        att = 1.0 / (a[0] + a[1] * dist + a[2] * dist * dist)
        if lt["cone"] <= 90.0:
            cd = vld @ lt["ld"]
            inside = cd >= np.cos(np.radians(lt["cone"]))
            att = np.where(inside, att * np.maximum(cd, 0.0) ** lt["exponent"], 0.0)
        return vld, att

    def _corrected(self, grad, index):
        m = len(grad)
        n = _normalize(grad @ self.normal_eye.T)
        p = self._eye_points(index)
        v = np.broadcast_to([0.0, 0.0, 1.0], (m, 3)) if self.parallel else _normalize(-p)
        amb, dif, spe = np.zeros(3), np.zeros((m, 3)), np.zeros((m, 3))
        for lt in self.lights:
            amb = amb + lt["amb"]
            if lt["positional"]:
                to_light = lt["pos"][None, :] - p
                dist = np.linalg.norm(to_light, axis=1)
                lv = _normalize(to_light)
                a = lt["atten"]
                att = 1.0 / (a[0] + a[1] * dist + a[2] * dist * dist)
                if lt["cone"] <= 90.0:
                    cd = -lv @ lt["ld"]
                    inside = cd >= np.cos(np.radians(lt["cone"]))
                    att = np.where(inside, att * np.maximum(cd, 0.0) ** lt["exponent"], 0.0)
            else:
                lv = np.broadcast_to(-lt["ld"], (m, 3))
                att = np.ones(m)
            nl = _dot(n, lv, self.two_sided)
            nh = _dot(n, _normalize(lv + v), self.two_sided)
            lit = nl > 0
            dif += (att * np.maximum(nl, 0.0))[:, None] * lt["dif"][None, :]
            pw = np.where(lit & (nh > 0), np.maximum(nh, 0.0) ** self.power, 0.0)
            spe += (att * pw)[:, None] * lt["spe"][None, :]
        return self.ka * amb[None, :] + self.kd * dif, self.ks * spe
