"""Pinhole camera with optional lens distortion and its mounting on the vehicle.

Pixel convention: pixel (row i, column j) has its centre at (u, v) = (j, i); the image spans
u in [-0.5, W - 0.5]. The principal point of an ideal centred sensor is ((W - 1) / 2, (H - 1) / 2).

Vehicle body frame (ISO 8855): x forward, y left, z up, origin on the ground at the centre of the front
bumper, so a body-frame x is the gap to whatever is ahead. The camera pose in the body is
`position_m` plus mounting angles: yaw > 0 turns the camera left, pitch > 0 tilts it down, roll > 0
turns it clockwise as seen from behind the camera. A rear camera is yaw = 180 deg.

Distortion is OpenCV's (k1, k2, p1, p2, k3) on normalised coordinates; `project` applies it and
`undistort_pixels` inverts it, so pose solvers always see ideal pinhole pixels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from golden.config_file import read_config_file
from golden.geometry import rot_x, rot_y, rot_z

F64 = NDArray[np.float64]

# camera axes expressed in the body frame, for a camera looking straight ahead (columns: cam x, y, z)
_R_BODY_CAM_NOMINAL = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


class CameraConfigError(ValueError):
    """A camera preset or file is invalid; the message says which field and what is allowed."""


@dataclass(frozen=True)
class Camera:
    name: str
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    dist: tuple[float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0)
    position_m: tuple[float, float, float] = (-2.0, 0.0, 1.3)
    yaw_deg: float = 0.0
    pitch_deg: float = 0.0
    roll_deg: float = 0.0
    description: str = field(default="", compare=False)

    # ---- intrinsics -------------------------------------------------------------------------
    @property
    def K(self) -> F64:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def has_distortion(self) -> bool:
        return any(c != 0.0 for c in self.dist)

    @property
    def hfov_deg(self) -> float:
        return math.degrees(2.0 * math.atan(self.width / 2.0 / self.fx))

    def distort_normalised(self, xy: ArrayLike) -> F64:
        """Ideal normalised coordinates (..., 2) -> distorted normalised coordinates (OpenCV model)."""
        p = np.asarray(xy, dtype=np.float64)
        k1, k2, p1, p2, k3 = self.dist
        x, y = p[..., 0], p[..., 1]
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        return np.stack([xd, yd], axis=-1)

    def project(self, P_cam: ArrayLike) -> F64:
        """Camera-frame points (..., 3) -> pixels (..., 2), distortion applied. Points must have z > 0."""
        P = np.asarray(P_cam, dtype=np.float64)
        xy = P[..., :2] / P[..., 2:3]
        if self.has_distortion:
            xy = self.distort_normalised(xy)
        return np.stack([self.fx * xy[..., 0] + self.cx, self.fy * xy[..., 1] + self.cy], axis=-1)

    def pixels_to_normalised(self, uv: ArrayLike) -> F64:
        """Ideal (undistorted) pixels -> normalised image coordinates q = ((u-cx)/fx, (v-cy)/fy)."""
        p = np.asarray(uv, dtype=np.float64)
        return np.stack([(p[..., 0] - self.cx) / self.fx, (p[..., 1] - self.cy) / self.fy], axis=-1)

    def normalised_to_pixels(self, xy: ArrayLike) -> F64:
        p = np.asarray(xy, dtype=np.float64)
        return np.stack([self.fx * p[..., 0] + self.cx, self.fy * p[..., 1] + self.cy], axis=-1)

    def undistort_pixels(self, uv: ArrayLike, iterations: int = 40) -> F64:
        """Distorted (observed) pixels -> ideal pinhole pixels, by fixed-point iteration.

        Converges to < 1e-10 px for the moderate distortion of automotive front cameras; pixels that do
        not converge (far outside the calibrated field) come back as NaN rather than a wrong value.
        """
        uv = np.asarray(uv, dtype=np.float64)
        if not self.has_distortion:
            return uv.copy()
        xd = self.pixels_to_normalised(uv)
        x = xd.copy()
        for _ in range(iterations):
            err = self.distort_normalised(x) - xd
            x = x - err
        bad = np.linalg.norm(self.distort_normalised(x) - xd, axis=-1) * self.fx > 1e-6
        out = self.normalised_to_pixels(x)
        out[bad] = np.nan
        return out

    # ---- extrinsics -------------------------------------------------------------------------
    @property
    def R_body_cam(self) -> F64:
        """Rotation taking camera-frame vectors to the body frame."""
        mount = (
            rot_z(math.radians(self.yaw_deg))
            @ rot_y(math.radians(self.pitch_deg))
            @ rot_x(math.radians(self.roll_deg))
        )
        return mount @ _R_BODY_CAM_NOMINAL

    @property
    def t_body_cam(self) -> F64:
        """Camera centre in the body frame (m)."""
        return np.asarray(self.position_m, dtype=np.float64)

    def cam_to_body(self, P_cam: ArrayLike) -> F64:
        P = np.asarray(P_cam, dtype=np.float64)
        return P @ self.R_body_cam.T + self.t_body_cam

    def body_to_cam(self, P_body: ArrayLike) -> F64:
        P = np.asarray(P_body, dtype=np.float64)
        return (P - self.t_body_cam) @ self.R_body_cam

    def with_pitch_offset(self, dpitch_deg: float) -> Camera:
        """The same camera pitched by an extra angle (road roughness, braking dive)."""
        return replace(self, pitch_deg=self.pitch_deg + dpitch_deg)

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name, "width": self.width, "height": self.height,
            "fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy, "dist": list(self.dist),
            "mount": {"position_m": list(self.position_m), "yaw_deg": self.yaw_deg,
                      "pitch_deg": self.pitch_deg, "roll_deg": self.roll_deg},
        }


def _from_hfov(name: str, width: int, height: int, hfov_deg: float, **kw: Any) -> Camera:
    f = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
    return Camera(name=name, width=width, height=height, fx=f, fy=f,
                  cx=(width - 1) / 2.0, cy=(height - 1) / 2.0, **kw)


PRESETS: dict[str, Camera] = {
    "eyeq3": _from_hfov("eyeq3", 1280, 960, 52.0,
                        description="Mobileye EyeQ3-class front module, 1280x960, HFOV 52 deg, 1.3 m high"),
    "hd": _from_hfov("hd", 1920, 1080, 50.0, description="1080p front camera, HFOV 50 deg, 1.3 m high"),
    # the NCAP approaches need the plate at 55-60 m (an onset by TTC 2.1 s at 72 km/h is 42 m, and a track
    # needs ~0.7 s to be certain): 19 px of plate width there, where eyeq3 gives 9.6 px (below what the
    # locator finds, golden/locate bench: recall 1.0 from 20 px)
    "narrow": _from_hfov("narrow", 1928, 1208, 40.0,
                         description="narrow forward camera (comma-class), 1928x1208, HFOV 40 deg, 1.3 m high"),
    "paper": Camera("paper", 512, 512, 986.0, 986.0, 255.5, 255.5,
                    description="the seed paper's camera: 512x512, 9.86 mm lens at a 10 um pitch (f = 986 px)"),
    "eyeq3-rear": replace(
        _from_hfov("eyeq3-rear", 1280, 960, 52.0), position_m=(-4.5, 0.0, 1.0), yaw_deg=180.0,
        description="the eyeq3 sensor as a rear camera at the tailgate, looking backwards"),
}


def preset(name: str) -> Camera:
    try:
        return PRESETS[name]
    except KeyError:
        raise CameraConfigError(
            f"unknown camera preset {name!r}; choose one of {', '.join(sorted(PRESETS))} "
            "or give a camera file (.json, .toml, .yaml)") from None


def _num(d: dict[str, Any], key: str, where: str, *, positive: bool = False) -> float:
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise CameraConfigError(f"{where}: '{key}' must be a finite number, got {v!r}")
    if positive and v <= 0:
        raise CameraConfigError(f"{where}: '{key}' must be > 0, got {v!r}")
    return float(v)


_TOP_KEYS = {"name", "preset", "width", "height", "fx", "fy", "cx", "cy", "hfov_deg", "dist", "mount",
             "description"}
_MOUNT_KEYS = {"position_m", "yaw_deg", "pitch_deg", "roll_deg"}


def camera_from_dict(d: dict[str, Any], where: str = "camera") -> Camera:
    """Build and validate a camera from a mapping (see docs/camera-file.md for the fields)."""
    if not isinstance(d, dict):
        raise CameraConfigError(f"{where}: expected a table/object of camera fields, got {type(d).__name__}")
    unknown = set(d) - _TOP_KEYS
    if unknown:
        raise CameraConfigError(f"{where}: unknown field(s) {sorted(unknown)}; allowed: {sorted(_TOP_KEYS)}")
    base: dict[str, Any] = preset(d["preset"]).to_dict() if "preset" in d else {}
    mount = dict(base.get("mount", {}))
    merged = {**base, **{k: v for k, v in d.items() if k not in ("mount", "preset")}}
    if "mount" in d:
        if not isinstance(d["mount"], dict):
            raise CameraConfigError(f"{where}: 'mount' must be a table with {sorted(_MOUNT_KEYS)}")
        bad = set(d["mount"]) - _MOUNT_KEYS
        if bad:
            raise CameraConfigError(f"{where}: unknown mount field(s) {sorted(bad)}; allowed: {sorted(_MOUNT_KEYS)}")
        mount.update(d["mount"])
    for k in ("width", "height"):
        if k not in merged:
            raise CameraConfigError(f"{where}: missing '{k}' (pixels)")
        v = merged[k]
        if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 16384:
            raise CameraConfigError(f"{where}: '{k}' must be an integer in 1..16384, got {v!r}")
    w, h = merged["width"], merged["height"]
    if "hfov_deg" in d:
        hfov = _num(merged, "hfov_deg", where, positive=True)
        if not hfov < 179.0:
            raise CameraConfigError(f"{where}: 'hfov_deg' must be below 179, got {hfov}")
        f = (w / 2.0) / math.tan(math.radians(hfov) / 2.0)
        if "fx" not in d:
            merged["fx"] = f
        if "fy" not in d:
            merged["fy"] = f
    for k in ("fx", "fy"):
        if k not in merged:
            raise CameraConfigError(f"{where}: give 'fx' and 'fy' (pixels) or 'hfov_deg'")
        _num(merged, k, where, positive=True)
    # a principal point not given in the file is the sensor centre (also when a preset is resized)
    if "cx" not in d:
        merged["cx"] = (w - 1) / 2.0
    if "cy" not in d:
        merged["cy"] = (h - 1) / 2.0
    for k in ("cx", "cy"):
        _num(merged, k, where)
    dist = merged.get("dist", [0.0] * 5)
    if not isinstance(dist, list) or len(dist) not in (4, 5) or not all(
            isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) for c in dist):
        raise CameraConfigError(f"{where}: 'dist' must be a list of 4 or 5 numbers [k1, k2, p1, p2(, k3)]")
    dist5 = tuple(float(c) for c in (list(dist) + [0.0])[:5])
    pos = mount.get("position_m", [-2.0, 0.0, 1.3])
    if not isinstance(pos, list) or len(pos) != 3 or not all(
            isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) for c in pos):
        raise CameraConfigError(f"{where}: 'mount.position_m' must be 3 numbers [x forward, y left, z up] in m")
    angles = {}
    for k in ("yaw_deg", "pitch_deg", "roll_deg"):
        angles[k] = _num(mount, k, f"{where}.mount") if k in mount else 0.0
    name = merged.get("name", "custom")
    if not isinstance(name, str) or not name:
        raise CameraConfigError(f"{where}: 'name' must be a non-empty string")
    return Camera(name=name, width=w, height=h, fx=float(merged["fx"]), fy=float(merged["fy"]),
                  cx=float(merged["cx"]), cy=float(merged["cy"]), dist=dist5,  # type: ignore[arg-type]
                  position_m=(float(pos[0]), float(pos[1]), float(pos[2])), **angles,
                  description=str(merged.get("description", "")))


def load_camera(path: str | Path) -> Camera:
    """Read a camera from a .json, .toml or .yaml/.yml file; errors name the file and the field."""
    data = read_config_file(path, CameraConfigError, "camera")
    p = Path(path)
    return camera_from_dict(data, where=str(p))


def get_camera(spec: str) -> Camera:
    """A preset name, or a path to a camera file."""
    if spec in PRESETS:
        return PRESETS[spec]
    if any(spec.endswith(s) for s in (".json", ".toml", ".yaml", ".yml")):
        return load_camera(spec)
    return preset(spec)
