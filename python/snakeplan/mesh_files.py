"""Triangle meshes from STL (ASCII or binary) and Wavefront OBJ files.

A small reader instead of numpy-stl/trimesh: obstacles only need vertices and triangles.
Errors are ``ValueError`` with the file and the problem.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from snakeplan.engine_defaults import MAX_MAGNITUDE
from snakeplan.input_files import read_input_bytes

MAX_VERTEX = MAX_MAGNITUDE  # the engine's bound: beyond it geometry overflows


def read_mesh(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (V, 3) float, triangles (F, 3) int) of an .stl or .obj file."""
    suffix = path.suffix.lower()
    data = read_input_bytes(path)  # a directory, FIFO or device is named as such, never read
    if suffix == ".stl":
        vertices, triangles = _read_stl(data)
    elif suffix == ".obj":
        vertices, triangles = _read_obj(data.decode("utf-8", errors="replace"))
    else:
        raise ValueError(f"unsupported mesh format '{path.suffix}' (use .stl or .obj)")
    if len(triangles) == 0:
        raise ValueError("the mesh has no triangles")
    if not np.all(np.isfinite(vertices)):
        raise ValueError("the mesh has non-finite vertex coordinates")
    if np.abs(vertices).max() > MAX_VERTEX:
        raise ValueError(f"the mesh has vertex coordinates larger than {MAX_VERTEX:g}")
    corners = vertices[triangles]
    doubled_area = np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
    if not (doubled_area > 0).any():
        raise ValueError(f"the mesh is degenerate: all {len(triangles)} triangles have zero area (no surface)")
    return vertices, triangles


def _read_stl(data: bytes) -> tuple[np.ndarray, np.ndarray]:
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        if 84 + 50 * count == len(data):
            return _weld(_binary_stl_corners(data, count))
    text = data.decode("utf-8", errors="replace")
    if not text.lstrip().lower().startswith("solid"):
        raise ValueError("not an STL file (neither binary of consistent size nor ASCII 'solid')")
    corners = [[float(v) for v in line.split()[1:4]] for line in text.splitlines()
               if line.strip().lower().startswith("vertex")]
    if len(corners) % 3 != 0:
        raise ValueError(f"ASCII STL has {len(corners)} vertices, not a multiple of 3 (truncated?)")
    return _weld(np.asarray(corners, dtype=float).reshape(-1, 3, 3))


def _binary_stl_corners(data: bytes, count: int) -> np.ndarray:
    record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
    return np.frombuffer(data, dtype=record, count=count, offset=84)["corners"].astype(float)


def _weld(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shared vertices from per-triangle corners (F, 3, 3)."""
    vertices, inverse = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    return vertices, inverse.reshape(-1, 3).astype(np.int64)


def _read_obj(text: str) -> tuple[np.ndarray, np.ndarray]:
    vertices: list[list[float]] = []
    triangles: list[list[int]] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        fields = raw.split("#", 1)[0].split()
        if not fields:
            continue
        if fields[0] == "v":
            if len(fields) < 4:
                raise ValueError(f"line {number}: a vertex needs 3 coordinates")
            vertices.append([float(v) for v in fields[1:4]])
        elif fields[0] == "f":
            if len(fields) < 4:
                raise ValueError(f"line {number}: a face needs at least 3 vertices")
            corners = []
            for token in fields[1:]:
                index = int(token.split("/", 1)[0])
                index = index - 1 if index > 0 else len(vertices) + index
                if not 0 <= index < len(vertices):
                    raise ValueError(f"line {number}: vertex index {token} out of range")
                corners.append(index)
            triangles.extend([corners[0], corners[k], corners[k + 1]] for k in range(1, len(corners) - 1))
    return np.asarray(vertices, dtype=float).reshape(-1, 3), np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
