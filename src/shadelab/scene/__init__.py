"""The scene model: cameras, lights, materials, meshes, primitives and scene files."""

from .camera import Camera, frustum, look_at, orthographic, perspective
from .lightmodel import DepthCue, Fog, LightModel
from .lights import (INVERSE_SQUARE, NO_ATTENUATION, AmbientLight, Attenuation, DirectionalLight,
                     PointLight, SpotLight)
from .material import Material
from .mesh import Mesh, face_normals, triangulate, vertex_normals
from .scene import Scene, SceneObject

__all__ = ["Camera", "look_at", "perspective", "orthographic", "frustum", "LightModel", "Fog",
           "DepthCue", "Attenuation", "AmbientLight", "DirectionalLight", "PointLight", "SpotLight",
           "INVERSE_SQUARE", "NO_ATTENUATION", "Material", "Mesh", "triangulate", "face_normals",
           "vertex_normals", "Scene", "SceneObject"]
