"""Type stubs for `import mien` (python/MienModule.cpp), so that editors complete it."""

from os import PathLike
from typing import Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

class FileFormatError(ValueError):
    """A file a reader cannot take: the message names the file, the line or field, and what was expected."""

class Pose:
    """An evaluated pose: the skin's and eyeballs' positions and normals."""
    def __init__(self) -> None: ...
    @property
    def positions(self) -> npt.NDArray[np.float32]:
        """The skin's vertex positions, N x 3 float32 (a view of the pose's storage: no copy)."""
    @property
    def normals(self) -> npt.NDArray[np.float32]:
        """The skin's vertex normals, N x 3 float32 (unit length)."""
    @property
    def left_eye(self) -> npt.NDArray[np.float32]:
        """The left eyeball's vertex positions (the subject's left), M x 3 float32."""
    @property
    def right_eye(self) -> npt.NDArray[np.float32]:
        """The right eyeball's vertex positions, M x 3 float32."""

class Face:
    """A face: its mesh, rig, expression library and clips (a Mien document)."""
    @property
    def vertex_count(self) -> int: ...
    @property
    def triangle_count(self) -> int: ...
    @property
    def triangles(self) -> npt.NDArray[np.int32]:
        """The skin's triangles, T x 3 int32 vertex indices (a copy)."""
    @property
    def rest_positions(self) -> npt.NDArray[np.float32]:
        """The skin at rest, N x 3 float32 (a copy)."""
    @property
    def primitives(self) -> List[str]:
        """The primitives' names, in order: the muscles' contractions, then jaw, eyelids, gaze, head."""
    def primitive(self, name: str) -> Dict[str, Union[str, float]]:
        """A primitive's unit, group, usual range (usual_min, usual_max), default and mirror."""
    def defaults(self) -> Dict[str, float]:
        """Every primitive's default value, by name."""
    @property
    def library(self) -> List[str]:
        """The expression library's names, in order."""
    def expression(self, name: str) -> Dict[str, float]:
        """The pose an expression asks for: every primitive's value, by name."""
    @property
    def clips(self) -> List[str]:
        """The clips' names."""
    def clip(self, name: str, time: float) -> Dict[str, float]:
        """A clip's primitive values at `time` (seconds), by name."""
    def clip_range(self, name: str) -> Tuple[float, float, float]:
        """A clip's (start, end, fps)."""
    def evaluate(self, values: Dict[str, float] = ..., into: Optional[Pose] = None) -> Pose:
        """The pose of these primitive values (name -> value; the rest at their defaults).

        With `into`, that Pose's arrays are overwritten in place (no allocation) and it is returned.
        An unknown primitive name raises KeyError."""
    def render(
        self,
        values: Dict[str, float] = ...,
        camera: str = "front",
        size: Tuple[int, int] = (512, 512),
        display: str = "smooth",
    ) -> npt.NDArray[np.uint8]:
        """An offscreen image of the posed face, H x W x 3 uint8 (needs an X server).

        camera: front, left, right, three-quarter or top; display: smooth, flat, wireframe, wireframe-xray, points or comic."""
    def save(self, path: Union[str, PathLike[str]]) -> None:
        """Saves the face as a Mien project (atomically: written beside, then renamed)."""
    @property
    def warnings(self) -> List[str]:
        """What the reader noticed when the face was loaded."""

def default_face(triangles: int = 30000) -> Face:
    """The built-in face: a generated head with its muscles, tags, eyes, expression library and clips,
    of about `triangles` skin triangles (2000 to 4000000)."""

def load(path: Union[str, PathLike[str]], importer: str = "") -> Face:
    """A project (.mien), Waters' face data or any mesh an importer reads (OBJ, PLY, STL, glTF, ...).

    Raises mien.FileFormatError naming the file and what was expected."""
