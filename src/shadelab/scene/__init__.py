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

from . import primitives, presets
from .files import SceneError, load_scene, loads_scene, save_scene, scene_from_dict, scene_to_dict
from .io import MeshFileError, load_merged_mesh, load_mesh, save_obj
from .presets import MATERIALS, default_scene
from .primitives import (cone, cube, cylinder, grid, icosphere, plane, sphere_with_triangles, teapot,
                         torus, uv_sphere)

__all__ += ["primitives", "presets", "SceneError", "load_scene", "loads_scene", "save_scene",
            "scene_from_dict", "scene_to_dict", "MeshFileError", "load_mesh", "load_merged_mesh",
            "save_obj", "MATERIALS", "default_scene", "uv_sphere", "sphere_with_triangles",
            "icosphere", "torus", "cube", "plane", "grid", "cylinder", "cone", "teapot"]
