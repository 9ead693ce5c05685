"""World backend: the Baxter description loaded (URDF copy with absolute mesh paths, SRDF pairs, joint indices).

The facts (home pose, joint and link names, where the description is installed) are ``robot/baxter.py``'s.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

from tmp_idan_cli.errors import TmpIdanError
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm


def home(arm: Arm) -> tuple[float, ...]:
    return baxter.HOME[arm]


def arm_joint_names(arm: Arm) -> tuple[str, ...]:
    return baxter.ARM_JOINTS[arm]


def finger_joint_names(arm: Arm) -> tuple[str, str]:
    return baxter.FINGER_JOINTS[arm]


def finger_link_prefix(arm: Arm) -> str:
    return baxter.FINGER_LINK_PREFIX[arm]


def gripper_link_name(arm: Arm) -> str:
    return baxter.GRIPPER_LINK[arm]


@lru_cache(maxsize=1)
def description_dir() -> Path:
    """The installed ``baxter_description`` folder of example-robot-data (its cmeel prefix)."""
    try:
        dist = distribution(baxter.DESCRIPTION_DISTRIBUTION)
    except PackageNotFoundError as exc:  # pragma: no cover - the dependency is declared
        raise RuntimeError("example-robot-data is not installed (pip install example-robot-data)") from exc
    path = Path(str(dist.locate_file(baxter.DESCRIPTION_DIR)))
    if not (path / baxter.URDF_FILE).is_file():
        raise RuntimeError(f"Baxter URDF not found under {path}")
    return path


def _writable_folder(path: Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except (OSError, RuntimeError):  # RuntimeError: Path.home() without a home
        return False
    return True


@lru_cache(maxsize=1)
def cache_dir() -> Path:
    """Where the generated URDF copy lives: ``$TMP_IDAN_CACHE``, else ``~/.cache/tmp-idan``.

    An unusable home (unset, read-only, not a folder) falls back to a folder in the temporary
    directory; an unusable ``TMP_IDAN_CACHE`` is the user's explicit choice, so it is refused
    with what to set instead of being silently replaced.
    """
    root = os.environ.get("TMP_IDAN_CACHE")
    if root:
        path = Path(root)
        if not _writable_folder(path):
            raise TmpIdanError(f"TMP_IDAN_CACHE={root} is not a writable folder: set it to one, or unset it "
                               "to use ~/.cache/tmp-idan")
        return path
    try:
        home_cache = Path.home() / ".cache" / "tmp-idan"
    except RuntimeError:  # no HOME and no password entry
        home_cache = None
    if home_cache is not None and _writable_folder(home_cache):
        return home_cache
    fallback = Path(tempfile.gettempdir()) / f"tmp-idan-cache-{os.getuid() if hasattr(os, 'getuid') else 0}"
    if not _writable_folder(fallback):
        raise TmpIdanError(f"no writable cache folder ({home_cache} and {fallback} are not): set "
                           "TMP_IDAN_CACHE to a writable folder")
    return fallback


@lru_cache(maxsize=1)
def urdf_path() -> Path:
    """A generated copy of the URDF whose ``package://`` mesh paths are absolute.

    pybullet cannot resolve ROS package URIs; the copy is keyed by the source's content hash so a
    changed installation regenerates it, and it is written atomically so parallel runs never read
    half a file.
    """
    src = description_dir() / baxter.URDF_FILE
    text = src.read_text()
    digest = hashlib.sha1(text.encode() + str(src).encode()).hexdigest()[:12]
    out = cache_dir() / f"baxter-{digest}.urdf"
    if not out.is_file():
        fixed = text.replace(baxter.DESCRIPTION_PACKAGE_PREFIX, str(description_dir()) + "/")
        tmp = out.with_suffix(f".{os.getpid()}.tmp")
        try:
            tmp.write_text(fixed)
            tmp.replace(out)
        except OSError as error:  # a full disk: the user's to fix, and to be told where
            tmp.unlink(missing_ok=True)
            raise TmpIdanError(f"cannot write {out}: {error.strerror} (set TMP_IDAN_CACHE to another "
                               "folder)") from None
    return out


@lru_cache(maxsize=1)
def srdf_disabled_pairs() -> tuple[tuple[str, str], ...]:
    """Link pairs the SRDF declares never in collision (adjacent, default, never, user)."""
    text = (description_dir() / baxter.SRDF_FILE).read_text()
    return tuple(re.findall(r'<disable_collisions\s+link1="([^"]+)"\s+link2="([^"]+)"', text))


@dataclass(frozen=True)
class BaxterIndices:
    """Joint and link indices of one loaded Baxter body, looked up by name (they are not contiguous)."""

    joint_index: dict[str, int]  # joint name -> index (== child link index in pybullet)
    link_index: dict[str, int]  # link name -> index; the base link is -1
    parent_link: dict[int, int]  # link index -> parent link index
    movable: tuple[int, ...]  # indices of non-fixed joints, in index order
    lower: dict[int, float]
    upper: dict[int, float]
    max_force: dict[int, float]

    def arm_joints(self, arm: Arm) -> tuple[int, ...]:
        return tuple(self.joint_index[n] for n in arm_joint_names(arm))

    def finger_joints(self, arm: Arm) -> tuple[int, int]:
        a, b = finger_joint_names(arm)
        return (self.joint_index[a], self.joint_index[b])

    def gripper_link(self, arm: Arm) -> int:
        return self.link_index[gripper_link_name(arm)]

    def hand_links(self, arm: Arm) -> frozenset[int]:
        """The gripper base and finger links, which may touch an object being grasped."""
        prefix = finger_link_prefix(arm)
        names = [n for n in self.link_index if n.startswith(prefix)]
        names += [f"{arm.value}_gripper_base_link", gripper_link_name(arm), f"{arm.value}_hand"]
        return frozenset(self.link_index[n] for n in names if n in self.link_index)

    def arm_limits(self, arm: Arm) -> tuple[tuple[float, ...], tuple[float, ...]]:
        js = self.arm_joints(arm)
        return tuple(self.lower[j] for j in js), tuple(self.upper[j] for j in js)


def read_indices(p, client: int, body: int) -> BaxterIndices:  # type: ignore[no-untyped-def]
    """Read names, limits and efforts of a loaded Baxter through pybullet module ``p``."""
    joint_index: dict[str, int] = {}
    link_index: dict[str, int] = {"base": -1}
    parent: dict[int, int] = {}
    movable: list[int] = []
    lower: dict[int, float] = {}
    upper: dict[int, float] = {}
    force: dict[int, float] = {}
    for j in range(p.getNumJoints(body, physicsClientId=client)):
        info = p.getJointInfo(body, j, physicsClientId=client)
        joint_index[info[1].decode()] = j
        link_index[info[12].decode()] = j
        parent[j] = info[16]
        if info[2] != p.JOINT_FIXED:
            movable.append(j)
            lower[j], upper[j] = float(info[8]), float(info[9])
            force[j] = float(info[10]) if info[10] > 0 else 50.0
    return BaxterIndices(joint_index, link_index, parent, tuple(movable), lower, upper, force)
