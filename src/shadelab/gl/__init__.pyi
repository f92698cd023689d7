# Type hints of shadelab.gl, written by tests/tools/gl_stub.py from the runtime
# exports: do not edit by hand (tests/gl/test_stub.py checks it is up to date).
import ctypes
from collections.abc import Callable
from typing import Any, NoReturn, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .api.nurbs import GLUnurbs as GLUnurbs
from .api.quadrics import GLUquadric as GLUquadric
from .api.selection import GLSelectRecord as GLSelectRecord
from .api.tess import GLUtesselator as GLUtesselator
from .context import Context as Context
from .context import GLError as GLError
from .context import current_context as current_context

# what PyOpenGL takes for a GL array: a NumPy array or anything it converts, bytes, ctypes
_Array: TypeAlias = ArrayLike | bytes | bytearray | memoryview | ctypes.Array[Any]
# a pointer argument: an array, an offset into the bound buffer object, or None
_Pointer: TypeAlias = _Array | int | ctypes.c_void_p | None
# a GLboolean: GL_TRUE/GL_FALSE or a Python bool
_Bool: TypeAlias = bool | int
# what a glGet* returns: one value (a NumPy scalar) or an array of the state's length
_Got: TypeAlias = NDArray[Any] | np.generic

__all__ = [
    'Context',
    'GLError',
    'GLSelectRecord',
    'GLUT_3_2_CORE_PROFILE',
    'GLUT_ACCUM',
    'GLUT_ACTION_CONTINUE_EXECUTION',
    'GLUT_ACTION_EXIT',
    'GLUT_ACTION_GLUTMAINLOOP_RETURNS',
    'GLUT_ACTION_ON_WINDOW_CLOSE',
    'GLUT_ACTIVE_ALT',
    'GLUT_ACTIVE_CTRL',
    'GLUT_ACTIVE_SHIFT',
    'GLUT_ACTIVE_SUPER',
    'GLUT_ALLOW_DIRECT_CONTEXT',
    'GLUT_ALLOW_NEGATIVE_WINDOW_POSITION',
    'GLUT_ALPHA',
    'GLUT_API_VERSION',
    'GLUT_APPSTATUS_PAUSE',
    'GLUT_APPSTATUS_RESUME',
    'GLUT_AUX',
    'GLUT_AUX1',
    'GLUT_AUX2',
    'GLUT_AUX3',
    'GLUT_AUX4',
    'GLUT_BITMAP_8_BY_13',
    'GLUT_BITMAP_9_BY_15',
    'GLUT_BITMAP_HELVETICA_10',
    'GLUT_BITMAP_HELVETICA_12',
    'GLUT_BITMAP_HELVETICA_18',
    'GLUT_BITMAP_TIMES_ROMAN_10',
    'GLUT_BITMAP_TIMES_ROMAN_24',
    'GLUT_BLUE',
    'GLUT_BORDERLESS',
    'GLUT_CAPTIONLESS',
    'GLUT_COMPATIBILITY_PROFILE',
    'GLUT_CORE_PROFILE',
    'GLUT_CREATE_NEW_CONTEXT',
    'GLUT_CURSOR_BOTTOM_LEFT_CORNER',
    'GLUT_CURSOR_BOTTOM_RIGHT_CORNER',
    'GLUT_CURSOR_BOTTOM_SIDE',
    'GLUT_CURSOR_CROSSHAIR',
    'GLUT_CURSOR_CYCLE',
    'GLUT_CURSOR_DESTROY',
    'GLUT_CURSOR_FULL_CROSSHAIR',
    'GLUT_CURSOR_HELP',
    'GLUT_CURSOR_INFO',
    'GLUT_CURSOR_INHERIT',
    'GLUT_CURSOR_LEFT_ARROW',
    'GLUT_CURSOR_LEFT_RIGHT',
    'GLUT_CURSOR_LEFT_SIDE',
    'GLUT_CURSOR_NONE',
    'GLUT_CURSOR_RIGHT_ARROW',
    'GLUT_CURSOR_RIGHT_SIDE',
    'GLUT_CURSOR_SPRAY',
    'GLUT_CURSOR_TEXT',
    'GLUT_CURSOR_TOP_LEFT_CORNER',
    'GLUT_CURSOR_TOP_RIGHT_CORNER',
    'GLUT_CURSOR_TOP_SIDE',
    'GLUT_CURSOR_UP_DOWN',
    'GLUT_CURSOR_WAIT',
    'GLUT_DEBUG',
    'GLUT_DEPTH',
    'GLUT_DEVICE_IGNORE_KEY_REPEAT',
    'GLUT_DEVICE_KEY_REPEAT',
    'GLUT_DIRECT_RENDERING',
    'GLUT_DISPLAY_MODE_POSSIBLE',
    'GLUT_DOUBLE',
    'GLUT_DOWN',
    'GLUT_ELAPSED_TIME',
    'GLUT_ENTERED',
    'GLUT_FORCE_DIRECT_CONTEXT',
    'GLUT_FORCE_INDIRECT_CONTEXT',
    'GLUT_FORWARD_COMPATIBLE',
    'GLUT_FULLY_COVERED',
    'GLUT_FULLY_RETAINED',
    'GLUT_FULL_SCREEN',
    'GLUT_GAME_MODE_ACTIVE',
    'GLUT_GAME_MODE_DISPLAY_CHANGED',
    'GLUT_GAME_MODE_HEIGHT',
    'GLUT_GAME_MODE_PIXEL_DEPTH',
    'GLUT_GAME_MODE_POSSIBLE',
    'GLUT_GAME_MODE_REFRESH_RATE',
    'GLUT_GAME_MODE_WIDTH',
    'GLUT_GEOMETRY_VISUALIZE_NORMALS',
    'GLUT_GREEN',
    'GLUT_GUARD_CALLBACKS',
    'GLUT_HAS_DIAL_AND_BUTTON_BOX',
    'GLUT_HAS_JOYSTICK',
    'GLUT_HAS_KEYBOARD',
    'GLUT_HAS_MOUSE',
    'GLUT_HAS_MULTI',
    'GLUT_HAS_OVERLAY',
    'GLUT_HAS_SPACEBALL',
    'GLUT_HAS_TABLET',
    'GLUT_HIDDEN',
    'GLUT_INDEX',
    'GLUT_INIT_DISPLAY_MODE',
    'GLUT_INIT_FLAGS',
    'GLUT_INIT_MAJOR_VERSION',
    'GLUT_INIT_MINOR_VERSION',
    'GLUT_INIT_PROFILE',
    'GLUT_INIT_STATE',
    'GLUT_INIT_WINDOW_HEIGHT',
    'GLUT_INIT_WINDOW_WIDTH',
    'GLUT_INIT_WINDOW_X',
    'GLUT_INIT_WINDOW_Y',
    'GLUT_JOYSTICK_AXES',
    'GLUT_JOYSTICK_BUTTONS',
    'GLUT_JOYSTICK_BUTTON_A',
    'GLUT_JOYSTICK_BUTTON_B',
    'GLUT_JOYSTICK_BUTTON_C',
    'GLUT_JOYSTICK_BUTTON_D',
    'GLUT_JOYSTICK_POLL_RATE',
    'GLUT_KEY_ALT_L',
    'GLUT_KEY_ALT_R',
    'GLUT_KEY_BEGIN',
    'GLUT_KEY_CTRL_L',
    'GLUT_KEY_CTRL_R',
    'GLUT_KEY_DELETE',
    'GLUT_KEY_DOWN',
    'GLUT_KEY_END',
    'GLUT_KEY_F1',
    'GLUT_KEY_F10',
    'GLUT_KEY_F11',
    'GLUT_KEY_F12',
    'GLUT_KEY_F2',
    'GLUT_KEY_F3',
    'GLUT_KEY_F4',
    'GLUT_KEY_F5',
    'GLUT_KEY_F6',
    'GLUT_KEY_F7',
    'GLUT_KEY_F8',
    'GLUT_KEY_F9',
    'GLUT_KEY_HOME',
    'GLUT_KEY_INSERT',
    'GLUT_KEY_LEFT',
    'GLUT_KEY_NUM_LOCK',
    'GLUT_KEY_PAGE_DOWN',
    'GLUT_KEY_PAGE_UP',
    'GLUT_KEY_REPEAT_DEFAULT',
    'GLUT_KEY_REPEAT_OFF',
    'GLUT_KEY_REPEAT_ON',
    'GLUT_KEY_RIGHT',
    'GLUT_KEY_SHIFT_L',
    'GLUT_KEY_SHIFT_R',
    'GLUT_KEY_SUPER_L',
    'GLUT_KEY_SUPER_R',
    'GLUT_KEY_UP',
    'GLUT_LAYER_IN_USE',
    'GLUT_LEFT',
    'GLUT_LEFT_BUTTON',
    'GLUT_LUMINANCE',
    'GLUT_MENU_IN_USE',
    'GLUT_MENU_NOT_IN_USE',
    'GLUT_MENU_NUM_ITEMS',
    'GLUT_MIDDLE_BUTTON',
    'GLUT_MULTISAMPLE',
    'GLUT_NORMAL',
    'GLUT_NORMAL_DAMAGED',
    'GLUT_NOT_VISIBLE',
    'GLUT_NO_RECOVERY',
    'GLUT_NUM_BUTTON_BOX_BUTTONS',
    'GLUT_NUM_DIALS',
    'GLUT_NUM_MOUSE_BUTTONS',
    'GLUT_NUM_SPACEBALL_BUTTONS',
    'GLUT_NUM_TABLET_BUTTONS',
    'GLUT_OVERLAY',
    'GLUT_OVERLAY_DAMAGED',
    'GLUT_OVERLAY_POSSIBLE',
    'GLUT_OWNS_JOYSTICK',
    'GLUT_PARTIALLY_RETAINED',
    'GLUT_RED',
    'GLUT_RENDERING_CONTEXT',
    'GLUT_RGB',
    'GLUT_RGBA',
    'GLUT_RIGHT_BUTTON',
    'GLUT_SCREEN_HEIGHT',
    'GLUT_SCREEN_HEIGHT_MM',
    'GLUT_SCREEN_WIDTH',
    'GLUT_SCREEN_WIDTH_MM',
    'GLUT_SINGLE',
    'GLUT_SKIP_STALE_MOTION_EVENTS',
    'GLUT_SPACEBALL_BUTTON_A',
    'GLUT_SPACEBALL_BUTTON_B',
    'GLUT_SPACEBALL_BUTTON_C',
    'GLUT_SPACEBALL_BUTTON_D',
    'GLUT_SPACEBALL_BUTTON_E',
    'GLUT_SRGB',
    'GLUT_STENCIL',
    'GLUT_STEREO',
    'GLUT_STROKE_FONT_DRAW_JOIN_DOTS',
    'GLUT_STROKE_MONO_ROMAN',
    'GLUT_STROKE_ROMAN',
    'GLUT_TRANSPARENT_INDEX',
    'GLUT_TRY_DIRECT_CONTEXT',
    'GLUT_UP',
    'GLUT_USE_CURRENT_CONTEXT',
    'GLUT_VERSION',
    'GLUT_VIDEO_RESIZE_HEIGHT',
    'GLUT_VIDEO_RESIZE_HEIGHT_DELTA',
    'GLUT_VIDEO_RESIZE_IN_USE',
    'GLUT_VIDEO_RESIZE_POSSIBLE',
    'GLUT_VIDEO_RESIZE_WIDTH',
    'GLUT_VIDEO_RESIZE_WIDTH_DELTA',
    'GLUT_VIDEO_RESIZE_X',
    'GLUT_VIDEO_RESIZE_X_DELTA',
    'GLUT_VIDEO_RESIZE_Y',
    'GLUT_VIDEO_RESIZE_Y_DELTA',
    'GLUT_VISIBLE',
    'GLUT_WINDOW_ACCUM_ALPHA_SIZE',
    'GLUT_WINDOW_ACCUM_BLUE_SIZE',
    'GLUT_WINDOW_ACCUM_GREEN_SIZE',
    'GLUT_WINDOW_ACCUM_RED_SIZE',
    'GLUT_WINDOW_ALPHA_SIZE',
    'GLUT_WINDOW_BLUE_SIZE',
    'GLUT_WINDOW_BORDER_HEIGHT',
    'GLUT_WINDOW_BORDER_WIDTH',
    'GLUT_WINDOW_BUFFER_SIZE',
    'GLUT_WINDOW_COLORMAP_SIZE',
    'GLUT_WINDOW_CURSOR',
    'GLUT_WINDOW_DEPTH_SIZE',
    'GLUT_WINDOW_DOUBLEBUFFER',
    'GLUT_WINDOW_FORMAT_ID',
    'GLUT_WINDOW_GREEN_SIZE',
    'GLUT_WINDOW_HEADER_HEIGHT',
    'GLUT_WINDOW_HEIGHT',
    'GLUT_WINDOW_NUM_CHILDREN',
    'GLUT_WINDOW_NUM_SAMPLES',
    'GLUT_WINDOW_PARENT',
    'GLUT_WINDOW_RED_SIZE',
    'GLUT_WINDOW_RGBA',
    'GLUT_WINDOW_SRGB',
    'GLUT_WINDOW_STENCIL_SIZE',
    'GLUT_WINDOW_STEREO',
    'GLUT_WINDOW_WIDTH',
    'GLUT_WINDOW_X',
    'GLUT_WINDOW_Y',
    'GLUT_XLIB_IMPLEMENTATION',
    'GLU_AUTO_LOAD_MATRIX',
    'GLU_BEGIN',
    'GLU_CCW',
    'GLU_CULLING',
    'GLU_CW',
    'GLU_DISPLAY_MODE',
    'GLU_DOMAIN_DISTANCE',
    'GLU_EDGE_FLAG',
    'GLU_END',
    'GLU_ERROR',
    'GLU_EXTERIOR',
    'GLU_FILL',
    'GLU_FLAT',
    'GLU_INSIDE',
    'GLU_INTERIOR',
    'GLU_INVALID_ENUM',
    'GLU_INVALID_VALUE',
    'GLU_LINE',
    'GLU_MAP1_TRIM_2',
    'GLU_MAP1_TRIM_3',
    'GLU_NONE',
    'GLU_NURBS_BEGIN',
    'GLU_NURBS_BEGIN_DATA',
    'GLU_NURBS_COLOR',
    'GLU_NURBS_COLOR_DATA',
    'GLU_NURBS_END',
    'GLU_NURBS_END_DATA',
    'GLU_NURBS_ERROR',
    'GLU_NURBS_ERROR1',
    'GLU_NURBS_ERROR10',
    'GLU_NURBS_ERROR11',
    'GLU_NURBS_ERROR12',
    'GLU_NURBS_ERROR13',
    'GLU_NURBS_ERROR14',
    'GLU_NURBS_ERROR15',
    'GLU_NURBS_ERROR16',
    'GLU_NURBS_ERROR17',
    'GLU_NURBS_ERROR18',
    'GLU_NURBS_ERROR19',
    'GLU_NURBS_ERROR2',
    'GLU_NURBS_ERROR20',
    'GLU_NURBS_ERROR21',
    'GLU_NURBS_ERROR22',
    'GLU_NURBS_ERROR23',
    'GLU_NURBS_ERROR24',
    'GLU_NURBS_ERROR25',
    'GLU_NURBS_ERROR26',
    'GLU_NURBS_ERROR27',
    'GLU_NURBS_ERROR28',
    'GLU_NURBS_ERROR29',
    'GLU_NURBS_ERROR3',
    'GLU_NURBS_ERROR30',
    'GLU_NURBS_ERROR31',
    'GLU_NURBS_ERROR32',
    'GLU_NURBS_ERROR33',
    'GLU_NURBS_ERROR34',
    'GLU_NURBS_ERROR35',
    'GLU_NURBS_ERROR36',
    'GLU_NURBS_ERROR37',
    'GLU_NURBS_ERROR4',
    'GLU_NURBS_ERROR5',
    'GLU_NURBS_ERROR6',
    'GLU_NURBS_ERROR7',
    'GLU_NURBS_ERROR8',
    'GLU_NURBS_ERROR9',
    'GLU_NURBS_MODE',
    'GLU_NURBS_NORMAL',
    'GLU_NURBS_NORMAL_DATA',
    'GLU_NURBS_RENDERER',
    'GLU_NURBS_TESSELLATOR',
    'GLU_NURBS_TEXTURE_COORD',
    'GLU_NURBS_TEXTURE_COORD_DATA',
    'GLU_NURBS_VERTEX',
    'GLU_NURBS_VERTEX_DATA',
    'GLU_OBJECT_PARAMETRIC_ERROR',
    'GLU_OBJECT_PATH_LENGTH',
    'GLU_OUTLINE_PATCH',
    'GLU_OUTLINE_POLYGON',
    'GLU_OUTSIDE',
    'GLU_OUT_OF_MEMORY',
    'GLU_PARAMETRIC_ERROR',
    'GLU_PARAMETRIC_TOLERANCE',
    'GLU_PATH_LENGTH',
    'GLU_POINT',
    'GLU_SAMPLING_METHOD',
    'GLU_SAMPLING_TOLERANCE',
    'GLU_SILHOUETTE',
    'GLU_SMOOTH',
    'GLU_TESS_BEGIN',
    'GLU_TESS_BEGIN_DATA',
    'GLU_TESS_BOUNDARY_ONLY',
    'GLU_TESS_COMBINE',
    'GLU_TESS_COMBINE_DATA',
    'GLU_TESS_COORD_TOO_LARGE',
    'GLU_TESS_EDGE_FLAG',
    'GLU_TESS_EDGE_FLAG_DATA',
    'GLU_TESS_END',
    'GLU_TESS_END_DATA',
    'GLU_TESS_ERROR',
    'GLU_TESS_ERROR_DATA',
    'GLU_TESS_MAX_COORD',
    'GLU_TESS_MISSING_BEGIN_CONTOUR',
    'GLU_TESS_MISSING_BEGIN_POLYGON',
    'GLU_TESS_MISSING_END_CONTOUR',
    'GLU_TESS_MISSING_END_POLYGON',
    'GLU_TESS_NEED_COMBINE_CALLBACK',
    'GLU_TESS_TOLERANCE',
    'GLU_TESS_VERTEX',
    'GLU_TESS_VERTEX_DATA',
    'GLU_TESS_WINDING_ABS_GEQ_TWO',
    'GLU_TESS_WINDING_NEGATIVE',
    'GLU_TESS_WINDING_NONZERO',
    'GLU_TESS_WINDING_ODD',
    'GLU_TESS_WINDING_POSITIVE',
    'GLU_TESS_WINDING_RULE',
    'GLU_UNKNOWN',
    'GLU_U_STEP',
    'GLU_VERTEX',
    'GLU_V_STEP',
    'GLUnurbs',
    'GLUquadric',
    'GLUtesselator',
    'GL_2D',
    'GL_3D',
    'GL_3D_COLOR',
    'GL_3D_COLOR_TEXTURE',
    'GL_4D_COLOR_TEXTURE',
    'GL_ACCUM',
    'GL_ACCUM_ALPHA_BITS',
    'GL_ACCUM_BLUE_BITS',
    'GL_ACCUM_BUFFER_BIT',
    'GL_ACCUM_CLEAR_VALUE',
    'GL_ACCUM_GREEN_BITS',
    'GL_ACCUM_RED_BITS',
    'GL_ACTIVE_STENCIL_FACE_EXT',
    'GL_ACTIVE_TEXTURE',
    'GL_ADD',
    'GL_ADD_SIGNED',
    'GL_ALIASED_LINE_WIDTH_RANGE',
    'GL_ALIASED_POINT_SIZE_RANGE',
    'GL_ALL_ATTRIB_BITS',
    'GL_ALPHA',
    'GL_ALPHA12',
    'GL_ALPHA16',
    'GL_ALPHA4',
    'GL_ALPHA8',
    'GL_ALPHA_BIAS',
    'GL_ALPHA_BITS',
    'GL_ALPHA_SCALE',
    'GL_ALPHA_TEST',
    'GL_ALPHA_TEST_FUNC',
    'GL_ALPHA_TEST_REF',
    'GL_ALWAYS',
    'GL_AMBIENT',
    'GL_AMBIENT_AND_DIFFUSE',
    'GL_AND',
    'GL_AND_INVERTED',
    'GL_AND_REVERSE',
    'GL_ARRAY_BUFFER',
    'GL_ARRAY_BUFFER_BINDING',
    'GL_ATTRIB_STACK_DEPTH',
    'GL_AUTO_NORMAL',
    'GL_AUX0',
    'GL_AUX1',
    'GL_AUX2',
    'GL_AUX3',
    'GL_AUX_BUFFERS',
    'GL_BACK',
    'GL_BACK_LEFT',
    'GL_BACK_RIGHT',
    'GL_BGR',
    'GL_BGRA',
    'GL_BITMAP',
    'GL_BITMAP_TOKEN',
    'GL_BLEND',
    'GL_BLEND_COLOR',
    'GL_BLEND_DST',
    'GL_BLEND_DST_ALPHA',
    'GL_BLEND_DST_RGB',
    'GL_BLEND_EQUATION',
    'GL_BLEND_EQUATION_ALPHA',
    'GL_BLEND_EQUATION_RGB',
    'GL_BLEND_SRC',
    'GL_BLEND_SRC_ALPHA',
    'GL_BLEND_SRC_RGB',
    'GL_BLUE',
    'GL_BLUE_BIAS',
    'GL_BLUE_BITS',
    'GL_BLUE_SCALE',
    'GL_BUFFER_ACCESS',
    'GL_BUFFER_MAPPED',
    'GL_BUFFER_MAP_POINTER',
    'GL_BUFFER_SIZE',
    'GL_BUFFER_USAGE',
    'GL_BYTE',
    'GL_C3F_V3F',
    'GL_C4F_N3F_V3F',
    'GL_C4UB_V2F',
    'GL_C4UB_V3F',
    'GL_CCW',
    'GL_CLAMP',
    'GL_CLAMP_TO_BORDER',
    'GL_CLAMP_TO_EDGE',
    'GL_CLEAR',
    'GL_CLIENT_ACTIVE_TEXTURE',
    'GL_CLIENT_ALL_ATTRIB_BITS',
    'GL_CLIENT_ATTRIB_STACK_DEPTH',
    'GL_CLIENT_PIXEL_STORE_BIT',
    'GL_CLIENT_VERTEX_ARRAY_BIT',
    'GL_CLIP_PLANE0',
    'GL_CLIP_PLANE1',
    'GL_CLIP_PLANE2',
    'GL_CLIP_PLANE3',
    'GL_CLIP_PLANE4',
    'GL_CLIP_PLANE5',
    'GL_COEFF',
    'GL_COLOR',
    'GL_COLOR_ARRAY',
    'GL_COLOR_ARRAY_BUFFER_BINDING',
    'GL_COLOR_ARRAY_POINTER',
    'GL_COLOR_ARRAY_SIZE',
    'GL_COLOR_ARRAY_STRIDE',
    'GL_COLOR_ARRAY_TYPE',
    'GL_COLOR_BUFFER_BIT',
    'GL_COLOR_CLEAR_VALUE',
    'GL_COLOR_INDEX',
    'GL_COLOR_INDEXES',
    'GL_COLOR_LOGIC_OP',
    'GL_COLOR_MATERIAL',
    'GL_COLOR_MATERIAL_FACE',
    'GL_COLOR_MATERIAL_PARAMETER',
    'GL_COLOR_SUM',
    'GL_COLOR_WRITEMASK',
    'GL_COMBINE',
    'GL_COMBINE_ALPHA',
    'GL_COMBINE_RGB',
    'GL_COMPARE_R_TO_TEXTURE',
    'GL_COMPILE',
    'GL_COMPILE_AND_EXECUTE',
    'GL_CONSTANT',
    'GL_CONSTANT_ALPHA',
    'GL_CONSTANT_ATTENUATION',
    'GL_CONSTANT_COLOR',
    'GL_COPY',
    'GL_COPY_INVERTED',
    'GL_COPY_PIXEL_TOKEN',
    'GL_CULL_FACE',
    'GL_CULL_FACE_MODE',
    'GL_CURRENT_BIT',
    'GL_CURRENT_COLOR',
    'GL_CURRENT_FOG_COORD',
    'GL_CURRENT_FOG_COORDINATE',
    'GL_CURRENT_FOG_COORDINATE_EXT',
    'GL_CURRENT_NORMAL',
    'GL_CURRENT_PROGRAM',
    'GL_CURRENT_RASTER_COLOR',
    'GL_CURRENT_RASTER_DISTANCE',
    'GL_CURRENT_RASTER_INDEX',
    'GL_CURRENT_RASTER_POSITION',
    'GL_CURRENT_RASTER_POSITION_VALID',
    'GL_CURRENT_RASTER_SECONDARY_COLOR',
    'GL_CURRENT_RASTER_TEXTURE_COORDS',
    'GL_CURRENT_TEXTURE_COORDS',
    'GL_CW',
    'GL_DECAL',
    'GL_DECR',
    'GL_DECR_WRAP',
    'GL_DEPTH',
    'GL_DEPTH_BIAS',
    'GL_DEPTH_BITS',
    'GL_DEPTH_BUFFER_BIT',
    'GL_DEPTH_CLEAR_VALUE',
    'GL_DEPTH_COMPONENT',
    'GL_DEPTH_COMPONENT16',
    'GL_DEPTH_COMPONENT24',
    'GL_DEPTH_COMPONENT32',
    'GL_DEPTH_FUNC',
    'GL_DEPTH_RANGE',
    'GL_DEPTH_SCALE',
    'GL_DEPTH_TEST',
    'GL_DEPTH_TEXTURE_MODE',
    'GL_DEPTH_WRITEMASK',
    'GL_DIFFUSE',
    'GL_DITHER',
    'GL_DOMAIN',
    'GL_DONT_CARE',
    'GL_DOT3_RGB',
    'GL_DOT3_RGBA',
    'GL_DOUBLE',
    'GL_DOUBLEBUFFER',
    'GL_DRAW_BUFFER',
    'GL_DRAW_PIXEL_TOKEN',
    'GL_DST_ALPHA',
    'GL_DST_COLOR',
    'GL_DYNAMIC_COPY',
    'GL_DYNAMIC_DRAW',
    'GL_DYNAMIC_READ',
    'GL_EDGE_FLAG',
    'GL_EDGE_FLAG_ARRAY',
    'GL_ELEMENT_ARRAY_BUFFER',
    'GL_ELEMENT_ARRAY_BUFFER_BINDING',
    'GL_EMISSION',
    'GL_ENABLE_BIT',
    'GL_EQUAL',
    'GL_EQUIV',
    'GL_EVAL_BIT',
    'GL_EXP',
    'GL_EXP2',
    'GL_EXTENSIONS',
    'GL_EYE_LINEAR',
    'GL_EYE_PLANE',
    'GL_FALSE',
    'GL_FASTEST',
    'GL_FEEDBACK',
    'GL_FEEDBACK_BUFFER_POINTER',
    'GL_FEEDBACK_BUFFER_SIZE',
    'GL_FEEDBACK_BUFFER_TYPE',
    'GL_FILL',
    'GL_FIRST_VERTEX_CONVENTION',
    'GL_FLAT',
    'GL_FLOAT',
    'GL_FOG',
    'GL_FOG_BIT',
    'GL_FOG_COLOR',
    'GL_FOG_COORD',
    'GL_FOG_COORDINATE',
    'GL_FOG_COORDINATE_ARRAY',
    'GL_FOG_COORDINATE_ARRAY_EXT',
    'GL_FOG_COORDINATE_ARRAY_POINTER',
    'GL_FOG_COORDINATE_ARRAY_STRIDE',
    'GL_FOG_COORDINATE_ARRAY_TYPE',
    'GL_FOG_COORDINATE_EXT',
    'GL_FOG_COORDINATE_SOURCE',
    'GL_FOG_COORDINATE_SOURCE_EXT',
    'GL_FOG_COORD_ARRAY',
    'GL_FOG_COORD_ARRAY_POINTER',
    'GL_FOG_COORD_ARRAY_STRIDE',
    'GL_FOG_COORD_ARRAY_TYPE',
    'GL_FOG_COORD_SRC',
    'GL_FOG_DENSITY',
    'GL_FOG_END',
    'GL_FOG_HINT',
    'GL_FOG_INDEX',
    'GL_FOG_MODE',
    'GL_FOG_START',
    'GL_FRAGMENT_DEPTH',
    'GL_FRAGMENT_DEPTH_EXT',
    'GL_FRAGMENT_PROGRAM_ARB',
    'GL_FRAGMENT_SHADER_DERIVATIVE_HINT',
    'GL_FRONT',
    'GL_FRONT_AND_BACK',
    'GL_FRONT_FACE',
    'GL_FRONT_LEFT',
    'GL_FRONT_RIGHT',
    'GL_FUNC_ADD',
    'GL_FUNC_REVERSE_SUBTRACT',
    'GL_FUNC_SUBTRACT',
    'GL_GENERATE_MIPMAP',
    'GL_GENERATE_MIPMAP_HINT',
    'GL_GEQUAL',
    'GL_GREATER',
    'GL_GREEN',
    'GL_GREEN_BIAS',
    'GL_GREEN_BITS',
    'GL_GREEN_SCALE',
    'GL_HINT_BIT',
    'GL_INCR',
    'GL_INCR_WRAP',
    'GL_INDEX_ARRAY',
    'GL_INDEX_LOGIC_OP',
    'GL_INDEX_MODE',
    'GL_INDEX_OFFSET',
    'GL_INDEX_SHIFT',
    'GL_INT',
    'GL_INTENSITY',
    'GL_INTENSITY12',
    'GL_INTENSITY16',
    'GL_INTENSITY4',
    'GL_INTENSITY8',
    'GL_INTERPOLATE',
    'GL_INVALID_ENUM',
    'GL_INVALID_OPERATION',
    'GL_INVALID_VALUE',
    'GL_INVERT',
    'GL_KEEP',
    'GL_LAST_VERTEX_CONVENTION',
    'GL_LEFT',
    'GL_LEQUAL',
    'GL_LESS',
    'GL_LIGHT0',
    'GL_LIGHT1',
    'GL_LIGHT2',
    'GL_LIGHT3',
    'GL_LIGHT4',
    'GL_LIGHT5',
    'GL_LIGHT6',
    'GL_LIGHT7',
    'GL_LIGHTING',
    'GL_LIGHTING_BIT',
    'GL_LIGHT_MODEL_AMBIENT',
    'GL_LIGHT_MODEL_COLOR_CONTROL',
    'GL_LIGHT_MODEL_LOCAL_VIEWER',
    'GL_LIGHT_MODEL_TWO_SIDE',
    'GL_LINE',
    'GL_LINEAR',
    'GL_LINEAR_ATTENUATION',
    'GL_LINEAR_MIPMAP_LINEAR',
    'GL_LINEAR_MIPMAP_NEAREST',
    'GL_LINES',
    'GL_LINE_BIT',
    'GL_LINE_LOOP',
    'GL_LINE_RESET_TOKEN',
    'GL_LINE_SMOOTH',
    'GL_LINE_SMOOTH_HINT',
    'GL_LINE_STIPPLE',
    'GL_LINE_STIPPLE_PATTERN',
    'GL_LINE_STIPPLE_REPEAT',
    'GL_LINE_STRIP',
    'GL_LINE_TOKEN',
    'GL_LINE_WIDTH',
    'GL_LINE_WIDTH_GRANULARITY',
    'GL_LINE_WIDTH_RANGE',
    'GL_LIST_BASE',
    'GL_LIST_BIT',
    'GL_LIST_INDEX',
    'GL_LIST_MODE',
    'GL_LOAD',
    'GL_LOGIC_OP_MODE',
    'GL_LUMINANCE',
    'GL_LUMINANCE12',
    'GL_LUMINANCE12_ALPHA12',
    'GL_LUMINANCE12_ALPHA4',
    'GL_LUMINANCE16',
    'GL_LUMINANCE16_ALPHA16',
    'GL_LUMINANCE4',
    'GL_LUMINANCE4_ALPHA4',
    'GL_LUMINANCE6_ALPHA2',
    'GL_LUMINANCE8',
    'GL_LUMINANCE8_ALPHA8',
    'GL_LUMINANCE_ALPHA',
    'GL_MAP1_COLOR_4',
    'GL_MAP1_GRID_DOMAIN',
    'GL_MAP1_GRID_SEGMENTS',
    'GL_MAP1_INDEX',
    'GL_MAP1_NORMAL',
    'GL_MAP1_TEXTURE_COORD_1',
    'GL_MAP1_TEXTURE_COORD_2',
    'GL_MAP1_TEXTURE_COORD_3',
    'GL_MAP1_TEXTURE_COORD_4',
    'GL_MAP1_VERTEX_3',
    'GL_MAP1_VERTEX_4',
    'GL_MAP2_COLOR_4',
    'GL_MAP2_GRID_DOMAIN',
    'GL_MAP2_GRID_SEGMENTS',
    'GL_MAP2_INDEX',
    'GL_MAP2_NORMAL',
    'GL_MAP2_TEXTURE_COORD_1',
    'GL_MAP2_TEXTURE_COORD_2',
    'GL_MAP2_TEXTURE_COORD_3',
    'GL_MAP2_TEXTURE_COORD_4',
    'GL_MAP2_VERTEX_3',
    'GL_MAP2_VERTEX_4',
    'GL_MAP_COLOR',
    'GL_MAP_STENCIL',
    'GL_MATRIX_MODE',
    'GL_MAX',
    'GL_MAX_3D_TEXTURE_SIZE',
    'GL_MAX_ATTRIB_STACK_DEPTH',
    'GL_MAX_CLIENT_ATTRIB_STACK_DEPTH',
    'GL_MAX_CLIP_PLANES',
    'GL_MAX_CUBE_MAP_TEXTURE_SIZE',
    'GL_MAX_ELEMENTS_INDICES',
    'GL_MAX_ELEMENTS_VERTICES',
    'GL_MAX_EVAL_ORDER',
    'GL_MAX_LIGHTS',
    'GL_MAX_LIST_NESTING',
    'GL_MAX_MODELVIEW_STACK_DEPTH',
    'GL_MAX_NAME_STACK_DEPTH',
    'GL_MAX_PIXEL_MAP_TABLE',
    'GL_MAX_PROJECTION_STACK_DEPTH',
    'GL_MAX_SAMPLES',
    'GL_MAX_TEXTURE_LOD_BIAS',
    'GL_MAX_TEXTURE_SIZE',
    'GL_MAX_TEXTURE_STACK_DEPTH',
    'GL_MAX_TEXTURE_UNITS',
    'GL_MAX_VIEWPORT_DIMS',
    'GL_MIN',
    'GL_MIRRORED_REPEAT',
    'GL_MODELVIEW',
    'GL_MODELVIEW_MATRIX',
    'GL_MODELVIEW_STACK_DEPTH',
    'GL_MODULATE',
    'GL_MULT',
    'GL_MULTISAMPLE',
    'GL_MULTISAMPLE_BIT',
    'GL_N3F_V3F',
    'GL_NAME_STACK_DEPTH',
    'GL_NAND',
    'GL_NEAREST',
    'GL_NEAREST_MIPMAP_LINEAR',
    'GL_NEAREST_MIPMAP_NEAREST',
    'GL_NEVER',
    'GL_NICEST',
    'GL_NONE',
    'GL_NOOP',
    'GL_NOR',
    'GL_NORMALIZE',
    'GL_NORMAL_ARRAY',
    'GL_NORMAL_ARRAY_BUFFER_BINDING',
    'GL_NORMAL_ARRAY_POINTER',
    'GL_NORMAL_ARRAY_STRIDE',
    'GL_NORMAL_ARRAY_TYPE',
    'GL_NORMAL_MAP',
    'GL_NOTEQUAL',
    'GL_NO_ERROR',
    'GL_OBJECT_LINEAR',
    'GL_OBJECT_PLANE',
    'GL_ONE',
    'GL_ONE_MINUS_CONSTANT_ALPHA',
    'GL_ONE_MINUS_CONSTANT_COLOR',
    'GL_ONE_MINUS_DST_ALPHA',
    'GL_ONE_MINUS_DST_COLOR',
    'GL_ONE_MINUS_SRC_ALPHA',
    'GL_ONE_MINUS_SRC_COLOR',
    'GL_OPERAND0_ALPHA',
    'GL_OPERAND0_RGB',
    'GL_OPERAND1_ALPHA',
    'GL_OPERAND1_RGB',
    'GL_OPERAND2_ALPHA',
    'GL_OPERAND2_RGB',
    'GL_OR',
    'GL_ORDER',
    'GL_OR_INVERTED',
    'GL_OR_REVERSE',
    'GL_OUT_OF_MEMORY',
    'GL_PACK_ALIGNMENT',
    'GL_PACK_LSB_FIRST',
    'GL_PACK_ROW_LENGTH',
    'GL_PACK_SKIP_PIXELS',
    'GL_PACK_SKIP_ROWS',
    'GL_PACK_SWAP_BYTES',
    'GL_PASS_THROUGH_TOKEN',
    'GL_PERSPECTIVE_CORRECTION_HINT',
    'GL_PHONG_HINT_WIN',
    'GL_PHONG_WIN',
    'GL_PIXEL_MAP_A_TO_A',
    'GL_PIXEL_MAP_A_TO_A_SIZE',
    'GL_PIXEL_MAP_B_TO_B',
    'GL_PIXEL_MAP_B_TO_B_SIZE',
    'GL_PIXEL_MAP_G_TO_G',
    'GL_PIXEL_MAP_G_TO_G_SIZE',
    'GL_PIXEL_MAP_I_TO_A',
    'GL_PIXEL_MAP_I_TO_A_SIZE',
    'GL_PIXEL_MAP_I_TO_B',
    'GL_PIXEL_MAP_I_TO_B_SIZE',
    'GL_PIXEL_MAP_I_TO_G',
    'GL_PIXEL_MAP_I_TO_G_SIZE',
    'GL_PIXEL_MAP_I_TO_I',
    'GL_PIXEL_MAP_I_TO_I_SIZE',
    'GL_PIXEL_MAP_I_TO_R',
    'GL_PIXEL_MAP_I_TO_R_SIZE',
    'GL_PIXEL_MAP_R_TO_R',
    'GL_PIXEL_MAP_R_TO_R_SIZE',
    'GL_PIXEL_MAP_S_TO_S',
    'GL_PIXEL_MAP_S_TO_S_SIZE',
    'GL_PIXEL_MODE_BIT',
    'GL_POINT',
    'GL_POINTS',
    'GL_POINT_BIT',
    'GL_POINT_SIZE',
    'GL_POINT_SIZE_GRANULARITY',
    'GL_POINT_SIZE_RANGE',
    'GL_POINT_SMOOTH',
    'GL_POINT_SMOOTH_HINT',
    'GL_POINT_TOKEN',
    'GL_POLYGON',
    'GL_POLYGON_BIT',
    'GL_POLYGON_MODE',
    'GL_POLYGON_OFFSET_FACTOR',
    'GL_POLYGON_OFFSET_FILL',
    'GL_POLYGON_OFFSET_LINE',
    'GL_POLYGON_OFFSET_POINT',
    'GL_POLYGON_OFFSET_UNITS',
    'GL_POLYGON_SMOOTH',
    'GL_POLYGON_SMOOTH_HINT',
    'GL_POLYGON_STIPPLE',
    'GL_POLYGON_STIPPLE_BIT',
    'GL_POLYGON_TOKEN',
    'GL_POSITION',
    'GL_PREVIOUS',
    'GL_PRIMARY_COLOR',
    'GL_PROGRAM_POINT_SIZE',
    'GL_PROJECTION',
    'GL_PROJECTION_MATRIX',
    'GL_PROJECTION_STACK_DEPTH',
    'GL_PROVOKING_VERTEX',
    'GL_PROXY_TEXTURE_1D',
    'GL_PROXY_TEXTURE_2D',
    'GL_Q',
    'GL_QUADRATIC_ATTENUATION',
    'GL_QUADS',
    'GL_QUAD_STRIP',
    'GL_R',
    'GL_R3_G3_B2',
    'GL_READ_BUFFER',
    'GL_READ_ONLY',
    'GL_READ_WRITE',
    'GL_RED',
    'GL_RED_BIAS',
    'GL_RED_BITS',
    'GL_RED_SCALE',
    'GL_REFLECTION_MAP',
    'GL_RENDER',
    'GL_RENDERER',
    'GL_RENDER_MODE',
    'GL_REPEAT',
    'GL_REPLACE',
    'GL_RESCALE_NORMAL',
    'GL_RETURN',
    'GL_RGB',
    'GL_RGB10',
    'GL_RGB10_A2',
    'GL_RGB12',
    'GL_RGB16',
    'GL_RGB32F',
    'GL_RGB4',
    'GL_RGB5',
    'GL_RGB5_A1',
    'GL_RGB8',
    'GL_RGBA',
    'GL_RGBA12',
    'GL_RGBA16',
    'GL_RGBA2',
    'GL_RGBA32F',
    'GL_RGBA4',
    'GL_RGBA8',
    'GL_RGBA_MODE',
    'GL_RGB_SCALE',
    'GL_RIGHT',
    'GL_S',
    'GL_SAMPLES',
    'GL_SAMPLE_ALPHA_TO_COVERAGE',
    'GL_SAMPLE_ALPHA_TO_ONE',
    'GL_SAMPLE_BUFFERS',
    'GL_SAMPLE_COVERAGE',
    'GL_SAMPLE_COVERAGE_INVERT',
    'GL_SAMPLE_COVERAGE_VALUE',
    'GL_SCISSOR_BIT',
    'GL_SCISSOR_BOX',
    'GL_SCISSOR_TEST',
    'GL_SELECT',
    'GL_SELECTION_BUFFER_SIZE',
    'GL_SEPARATE_SPECULAR_COLOR',
    'GL_SET',
    'GL_SHADE_MODEL',
    'GL_SHADING_LANGUAGE_VERSION',
    'GL_SHININESS',
    'GL_SHORT',
    'GL_SINGLE_COLOR',
    'GL_SMOOTH',
    'GL_SOURCE0_ALPHA',
    'GL_SOURCE0_RGB',
    'GL_SOURCE1_ALPHA',
    'GL_SOURCE1_RGB',
    'GL_SOURCE2_ALPHA',
    'GL_SOURCE2_RGB',
    'GL_SPECULAR',
    'GL_SPHERE_MAP',
    'GL_SPOT_CUTOFF',
    'GL_SPOT_DIRECTION',
    'GL_SPOT_EXPONENT',
    'GL_SRC0_ALPHA',
    'GL_SRC0_RGB',
    'GL_SRC1_ALPHA',
    'GL_SRC1_RGB',
    'GL_SRC2_ALPHA',
    'GL_SRC2_RGB',
    'GL_SRC_ALPHA',
    'GL_SRC_ALPHA_SATURATE',
    'GL_SRC_COLOR',
    'GL_STACK_OVERFLOW',
    'GL_STACK_UNDERFLOW',
    'GL_STATIC_COPY',
    'GL_STATIC_DRAW',
    'GL_STATIC_READ',
    'GL_STENCIL',
    'GL_STENCIL_BACK_FAIL',
    'GL_STENCIL_BACK_FUNC',
    'GL_STENCIL_BACK_PASS_DEPTH_FAIL',
    'GL_STENCIL_BACK_PASS_DEPTH_PASS',
    'GL_STENCIL_BACK_REF',
    'GL_STENCIL_BACK_VALUE_MASK',
    'GL_STENCIL_BACK_WRITEMASK',
    'GL_STENCIL_BITS',
    'GL_STENCIL_BUFFER_BIT',
    'GL_STENCIL_CLEAR_VALUE',
    'GL_STENCIL_FAIL',
    'GL_STENCIL_FUNC',
    'GL_STENCIL_INDEX',
    'GL_STENCIL_PASS_DEPTH_FAIL',
    'GL_STENCIL_PASS_DEPTH_PASS',
    'GL_STENCIL_REF',
    'GL_STENCIL_TEST',
    'GL_STENCIL_TEST_TWO_SIDE_EXT',
    'GL_STENCIL_VALUE_MASK',
    'GL_STENCIL_WRITEMASK',
    'GL_STEREO',
    'GL_STREAM_COPY',
    'GL_STREAM_DRAW',
    'GL_STREAM_READ',
    'GL_SUBPIXEL_BITS',
    'GL_SUBTRACT',
    'GL_T',
    'GL_T2F_C3F_V3F',
    'GL_T2F_C4F_N3F_V3F',
    'GL_T2F_C4UB_V3F',
    'GL_T2F_N3F_V3F',
    'GL_T2F_V3F',
    'GL_T4F_C4F_N3F_V4F',
    'GL_T4F_V4F',
    'GL_TEXTURE',
    'GL_TEXTURE0',
    'GL_TEXTURE1',
    'GL_TEXTURE2',
    'GL_TEXTURE3',
    'GL_TEXTURE_1D',
    'GL_TEXTURE_2D',
    'GL_TEXTURE_3D',
    'GL_TEXTURE_ALPHA_SIZE',
    'GL_TEXTURE_BASE_LEVEL',
    'GL_TEXTURE_BINDING_1D',
    'GL_TEXTURE_BINDING_2D',
    'GL_TEXTURE_BINDING_3D',
    'GL_TEXTURE_BINDING_CUBE_MAP',
    'GL_TEXTURE_BIT',
    'GL_TEXTURE_BLUE_SIZE',
    'GL_TEXTURE_BORDER',
    'GL_TEXTURE_BORDER_COLOR',
    'GL_TEXTURE_COMPARE_FUNC',
    'GL_TEXTURE_COMPARE_MODE',
    'GL_TEXTURE_COMPONENTS',
    'GL_TEXTURE_COMPRESSION_HINT',
    'GL_TEXTURE_COORD_ARRAY',
    'GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING',
    'GL_TEXTURE_COORD_ARRAY_POINTER',
    'GL_TEXTURE_COORD_ARRAY_SIZE',
    'GL_TEXTURE_COORD_ARRAY_STRIDE',
    'GL_TEXTURE_COORD_ARRAY_TYPE',
    'GL_TEXTURE_CUBE_MAP',
    'GL_TEXTURE_DEPTH',
    'GL_TEXTURE_ENV',
    'GL_TEXTURE_ENV_COLOR',
    'GL_TEXTURE_ENV_MODE',
    'GL_TEXTURE_FILTER_CONTROL',
    'GL_TEXTURE_GEN_MODE',
    'GL_TEXTURE_GEN_Q',
    'GL_TEXTURE_GEN_R',
    'GL_TEXTURE_GEN_S',
    'GL_TEXTURE_GEN_T',
    'GL_TEXTURE_GREEN_SIZE',
    'GL_TEXTURE_HEIGHT',
    'GL_TEXTURE_INTENSITY_SIZE',
    'GL_TEXTURE_INTERNAL_FORMAT',
    'GL_TEXTURE_LOD_BIAS',
    'GL_TEXTURE_LUMINANCE_SIZE',
    'GL_TEXTURE_MAG_FILTER',
    'GL_TEXTURE_MATRIX',
    'GL_TEXTURE_MAX_LEVEL',
    'GL_TEXTURE_MAX_LOD',
    'GL_TEXTURE_MIN_FILTER',
    'GL_TEXTURE_MIN_LOD',
    'GL_TEXTURE_PRIORITY',
    'GL_TEXTURE_RED_SIZE',
    'GL_TEXTURE_RESIDENT',
    'GL_TEXTURE_STACK_DEPTH',
    'GL_TEXTURE_WIDTH',
    'GL_TEXTURE_WRAP_R',
    'GL_TEXTURE_WRAP_S',
    'GL_TEXTURE_WRAP_T',
    'GL_TRANSFORM_BIT',
    'GL_TRIANGLES',
    'GL_TRIANGLE_FAN',
    'GL_TRIANGLE_STRIP',
    'GL_TRUE',
    'GL_UNPACK_ALIGNMENT',
    'GL_UNPACK_IMAGE_HEIGHT',
    'GL_UNPACK_LSB_FIRST',
    'GL_UNPACK_ROW_LENGTH',
    'GL_UNPACK_SKIP_IMAGES',
    'GL_UNPACK_SKIP_PIXELS',
    'GL_UNPACK_SKIP_ROWS',
    'GL_UNPACK_SWAP_BYTES',
    'GL_UNSIGNED_BYTE',
    'GL_UNSIGNED_BYTE_3_3_2',
    'GL_UNSIGNED_INT',
    'GL_UNSIGNED_INT_8_8_8_8',
    'GL_UNSIGNED_INT_8_8_8_8_REV',
    'GL_UNSIGNED_SHORT',
    'GL_UNSIGNED_SHORT_4_4_4_4',
    'GL_UNSIGNED_SHORT_5_5_5_1',
    'GL_UNSIGNED_SHORT_5_6_5',
    'GL_V2F',
    'GL_V3F',
    'GL_VENDOR',
    'GL_VERSION',
    'GL_VERTEX_ARRAY',
    'GL_VERTEX_ARRAY_BUFFER_BINDING',
    'GL_VERTEX_ARRAY_POINTER',
    'GL_VERTEX_ARRAY_SIZE',
    'GL_VERTEX_ARRAY_STRIDE',
    'GL_VERTEX_ARRAY_TYPE',
    'GL_VERTEX_PROGRAM_ARB',
    'GL_VERTEX_PROGRAM_POINT_SIZE',
    'GL_VIEWPORT',
    'GL_VIEWPORT_BIT',
    'GL_WRITE_ONLY',
    'GL_XOR',
    'GL_ZERO',
    'GL_ZOOM_X',
    'GL_ZOOM_Y',
    'GLbitfield',
    'GLboolean',
    'GLbyte',
    'GLchar',
    'GLclampd',
    'GLclampf',
    'GLdouble',
    'GLdouble_2',
    'GLdouble_3',
    'GLdouble_4',
    'GLenum',
    'GLfixed',
    'GLfloat',
    'GLfloat_2',
    'GLfloat_3',
    'GLfloat_4',
    'GLhandle',
    'GLint',
    'GLint64',
    'GLintptr',
    'GLshort',
    'GLsizei',
    'GLsizeiptr',
    'GLubyte',
    'GLubyte_3',
    'GLuint',
    'GLuint64',
    'GLulong',
    'GLushort',
    'GLvoid',
    'GLvoidp',
    'as_8_bit',
    'buffer_offset',
    'current_context',
    'glAccum',
    'glActiveStencilFaceEXT',
    'glActiveTexture',
    'glAlphaFunc',
    'glAreTexturesResident',
    'glArrayElement',
    'glAttachShader',
    'glBegin',
    'glBeginQuery',
    'glBindBuffer',
    'glBindTexture',
    'glBindVertexArray',
    'glBitmap',
    'glBlendColor',
    'glBlendEquation',
    'glBlendEquationSeparate',
    'glBlendFunc',
    'glBlendFuncSeparate',
    'glBufferData',
    'glBufferSubData',
    'glCallList',
    'glCallLists',
    'glClear',
    'glClearAccum',
    'glClearColor',
    'glClearDepth',
    'glClearDepthf',
    'glClearIndex',
    'glClearStencil',
    'glClientActiveTexture',
    'glClipPlane',
    'glColor',
    'glColor3b',
    'glColor3bv',
    'glColor3d',
    'glColor3dv',
    'glColor3f',
    'glColor3fv',
    'glColor3i',
    'glColor3iv',
    'glColor3s',
    'glColor3sv',
    'glColor3ub',
    'glColor3ubv',
    'glColor3ui',
    'glColor3uiv',
    'glColor3us',
    'glColor3usv',
    'glColor4b',
    'glColor4bv',
    'glColor4d',
    'glColor4dv',
    'glColor4f',
    'glColor4fv',
    'glColor4i',
    'glColor4iv',
    'glColor4s',
    'glColor4sv',
    'glColor4ub',
    'glColor4ubv',
    'glColor4ui',
    'glColor4uiv',
    'glColor4us',
    'glColor4usv',
    'glColorMask',
    'glColorMaterial',
    'glColorPointer',
    'glColorPointerb',
    'glColorPointerd',
    'glColorPointerf',
    'glColorPointeri',
    'glColorPointers',
    'glColorPointerub',
    'glColorPointerui',
    'glColorPointerus',
    'glCompileShader',
    'glCompressedTexImage1D',
    'glCompressedTexImage2D',
    'glCompressedTexImage3D',
    'glCompressedTexSubImage1D',
    'glCompressedTexSubImage2D',
    'glCompressedTexSubImage3D',
    'glCopyPixels',
    'glCopyTexImage1D',
    'glCopyTexImage2D',
    'glCopyTexSubImage1D',
    'glCopyTexSubImage2D',
    'glCopyTexSubImage3D',
    'glCreateProgram',
    'glCreateShader',
    'glCullFace',
    'glDeleteBuffers',
    'glDeleteLists',
    'glDeleteQueries',
    'glDeleteTextures',
    'glDepthFunc',
    'glDepthMask',
    'glDepthRange',
    'glDisable',
    'glDisableClientState',
    'glDrawArrays',
    'glDrawBuffer',
    'glDrawElements',
    'glDrawPixels',
    'glDrawRangeElements',
    'glEdgeFlag',
    'glEdgeFlagPointer',
    'glEdgeFlagv',
    'glEnable',
    'glEnableClientState',
    'glEnableVertexAttribArray',
    'glEnd',
    'glEndList',
    'glEndQuery',
    'glEvalCoord1d',
    'glEvalCoord1dv',
    'glEvalCoord1f',
    'glEvalCoord1fv',
    'glEvalCoord2d',
    'glEvalCoord2dv',
    'glEvalCoord2f',
    'glEvalCoord2fv',
    'glEvalMesh1',
    'glEvalMesh2',
    'glEvalPoint1',
    'glEvalPoint2',
    'glFeedbackBuffer',
    'glFinish',
    'glFlush',
    'glFogCoordPointer',
    'glFogCoordPointerEXT',
    'glFogCoordd',
    'glFogCoorddEXT',
    'glFogCoorddv',
    'glFogCoorddvEXT',
    'glFogCoordf',
    'glFogCoordfEXT',
    'glFogCoordfv',
    'glFogCoordfvEXT',
    'glFogf',
    'glFogfv',
    'glFogi',
    'glFogiv',
    'glFrontFace',
    'glFrustum',
    'glGenBuffers',
    'glGenLists',
    'glGenQueries',
    'glGenTextures',
    'glGenVertexArrays',
    'glGenerateMipmap',
    'glGetBoolean',
    'glGetBooleanv',
    'glGetBufferParameteriv',
    'glGetBufferPointerv',
    'glGetBufferSubData',
    'glGetClipPlane',
    'glGetCompressedTexImage',
    'glGetDouble',
    'glGetDoublev',
    'glGetError',
    'glGetFloat',
    'glGetFloatv',
    'glGetInteger',
    'glGetIntegerv',
    'glGetLightfv',
    'glGetLightiv',
    'glGetMapdv',
    'glGetMapfv',
    'glGetMapiv',
    'glGetMaterialfv',
    'glGetMaterialiv',
    'glGetPixelMapfv',
    'glGetPixelMapuiv',
    'glGetPixelMapusv',
    'glGetPointerv',
    'glGetPolygonStipple',
    'glGetQueryObjectiv',
    'glGetQueryObjectuiv',
    'glGetQueryiv',
    'glGetString',
    'glGetTexEnvfv',
    'glGetTexEnviv',
    'glGetTexGendv',
    'glGetTexGenfv',
    'glGetTexGeniv',
    'glGetTexImage',
    'glGetTexLevelParameterfv',
    'glGetTexLevelParameteriv',
    'glGetTexParameterfv',
    'glGetTexParameteriv',
    'glGetUniformLocation',
    'glHint',
    'glIndexMask',
    'glIndexPointer',
    'glIndexd',
    'glIndexdv',
    'glIndexf',
    'glIndexfv',
    'glIndexi',
    'glIndexiv',
    'glIndexs',
    'glIndexsv',
    'glIndexub',
    'glIndexubv',
    'glInitNames',
    'glInterleavedArrays',
    'glIsBuffer',
    'glIsEnabled',
    'glIsList',
    'glIsQuery',
    'glIsTexture',
    'glLight',
    'glLightModelf',
    'glLightModelfv',
    'glLightModeli',
    'glLightModeliv',
    'glLightf',
    'glLightfv',
    'glLighti',
    'glLightiv',
    'glLineStipple',
    'glLineWidth',
    'glLinkProgram',
    'glListBase',
    'glLoadIdentity',
    'glLoadMatrixd',
    'glLoadMatrixf',
    'glLoadName',
    'glLoadTransposeMatrixd',
    'glLoadTransposeMatrixf',
    'glLogicOp',
    'glMap1d',
    'glMap1f',
    'glMap2d',
    'glMap2f',
    'glMapBuffer',
    'glMapGrid1d',
    'glMapGrid1f',
    'glMapGrid2d',
    'glMapGrid2f',
    'glMaterial',
    'glMaterialf',
    'glMaterialfv',
    'glMateriali',
    'glMaterialiv',
    'glMatrixMode',
    'glMultMatrixd',
    'glMultMatrixf',
    'glMultTransposeMatrixd',
    'glMultTransposeMatrixf',
    'glMultiDrawArrays',
    'glMultiDrawElements',
    'glMultiTexCoord1d',
    'glMultiTexCoord1dv',
    'glMultiTexCoord1f',
    'glMultiTexCoord1fv',
    'glMultiTexCoord1i',
    'glMultiTexCoord1iv',
    'glMultiTexCoord1s',
    'glMultiTexCoord1sv',
    'glMultiTexCoord2d',
    'glMultiTexCoord2dv',
    'glMultiTexCoord2f',
    'glMultiTexCoord2fv',
    'glMultiTexCoord2i',
    'glMultiTexCoord2iv',
    'glMultiTexCoord2s',
    'glMultiTexCoord2sv',
    'glMultiTexCoord3d',
    'glMultiTexCoord3dv',
    'glMultiTexCoord3f',
    'glMultiTexCoord3fv',
    'glMultiTexCoord3i',
    'glMultiTexCoord3iv',
    'glMultiTexCoord3s',
    'glMultiTexCoord3sv',
    'glMultiTexCoord4d',
    'glMultiTexCoord4dv',
    'glMultiTexCoord4f',
    'glMultiTexCoord4fv',
    'glMultiTexCoord4i',
    'glMultiTexCoord4iv',
    'glMultiTexCoord4s',
    'glMultiTexCoord4sv',
    'glNewList',
    'glNormal',
    'glNormal3b',
    'glNormal3bv',
    'glNormal3d',
    'glNormal3dv',
    'glNormal3f',
    'glNormal3fv',
    'glNormal3i',
    'glNormal3iv',
    'glNormal3s',
    'glNormal3sv',
    'glNormalPointer',
    'glNormalPointerb',
    'glNormalPointerd',
    'glNormalPointerf',
    'glNormalPointeri',
    'glNormalPointers',
    'glOrtho',
    'glPassThrough',
    'glPixelMapfv',
    'glPixelMapuiv',
    'glPixelMapusv',
    'glPixelStoref',
    'glPixelStorei',
    'glPixelTransferf',
    'glPixelTransferi',
    'glPixelZoom',
    'glPointParameterf',
    'glPointParameterfv',
    'glPointParameteri',
    'glPointParameteriv',
    'glPointSize',
    'glPolygonMode',
    'glPolygonOffset',
    'glPolygonStipple',
    'glPopAttrib',
    'glPopClientAttrib',
    'glPopMatrix',
    'glPopName',
    'glPrioritizeTextures',
    'glPushAttrib',
    'glPushClientAttrib',
    'glPushMatrix',
    'glPushName',
    'glRasterPos',
    'glRasterPos2d',
    'glRasterPos2dv',
    'glRasterPos2f',
    'glRasterPos2fv',
    'glRasterPos2i',
    'glRasterPos2iv',
    'glRasterPos2s',
    'glRasterPos2sv',
    'glRasterPos3d',
    'glRasterPos3dv',
    'glRasterPos3f',
    'glRasterPos3fv',
    'glRasterPos3i',
    'glRasterPos3iv',
    'glRasterPos3s',
    'glRasterPos3sv',
    'glRasterPos4d',
    'glRasterPos4dv',
    'glRasterPos4f',
    'glRasterPos4fv',
    'glRasterPos4i',
    'glRasterPos4iv',
    'glRasterPos4s',
    'glRasterPos4sv',
    'glReadBuffer',
    'glReadPixels',
    'glReadPixelsb',
    'glReadPixelsd',
    'glReadPixelsf',
    'glReadPixelsi',
    'glReadPixelss',
    'glReadPixelsub',
    'glReadPixelsui',
    'glReadPixelsus',
    'glRectd',
    'glRectdv',
    'glRectf',
    'glRectfv',
    'glRecti',
    'glRectiv',
    'glRects',
    'glRectsv',
    'glRenderMode',
    'glRotate',
    'glRotated',
    'glRotatef',
    'glSampleCoverage',
    'glScale',
    'glScaled',
    'glScalef',
    'glScissor',
    'glSecondaryColor3b',
    'glSecondaryColor3bv',
    'glSecondaryColor3d',
    'glSecondaryColor3dv',
    'glSecondaryColor3f',
    'glSecondaryColor3fv',
    'glSecondaryColor3i',
    'glSecondaryColor3iv',
    'glSecondaryColor3s',
    'glSecondaryColor3sv',
    'glSecondaryColor3ub',
    'glSecondaryColor3ubv',
    'glSecondaryColor3ui',
    'glSecondaryColor3uiv',
    'glSecondaryColor3us',
    'glSecondaryColor3usv',
    'glSecondaryColorPointer',
    'glSelectBuffer',
    'glShadeModel',
    'glShaderSource',
    'glStencilFunc',
    'glStencilFuncSeparate',
    'glStencilMask',
    'glStencilMaskSeparate',
    'glStencilOp',
    'glStencilOpSeparate',
    'glTexCoord',
    'glTexCoord1d',
    'glTexCoord1dv',
    'glTexCoord1f',
    'glTexCoord1fv',
    'glTexCoord1i',
    'glTexCoord1iv',
    'glTexCoord1s',
    'glTexCoord1sv',
    'glTexCoord2d',
    'glTexCoord2dv',
    'glTexCoord2f',
    'glTexCoord2fv',
    'glTexCoord2i',
    'glTexCoord2iv',
    'glTexCoord2s',
    'glTexCoord2sv',
    'glTexCoord3d',
    'glTexCoord3dv',
    'glTexCoord3f',
    'glTexCoord3fv',
    'glTexCoord3i',
    'glTexCoord3iv',
    'glTexCoord3s',
    'glTexCoord3sv',
    'glTexCoord4d',
    'glTexCoord4dv',
    'glTexCoord4f',
    'glTexCoord4fv',
    'glTexCoord4i',
    'glTexCoord4iv',
    'glTexCoord4s',
    'glTexCoord4sv',
    'glTexCoordPointer',
    'glTexCoordPointerf',
    'glTexEnvf',
    'glTexEnvfv',
    'glTexEnvi',
    'glTexEnviv',
    'glTexGend',
    'glTexGendv',
    'glTexGenf',
    'glTexGenfv',
    'glTexGeni',
    'glTexGeniv',
    'glTexImage1D',
    'glTexImage2D',
    'glTexImage3D',
    'glTexParameterf',
    'glTexParameterfv',
    'glTexParameteri',
    'glTexParameteriv',
    'glTexSubImage1D',
    'glTexSubImage2D',
    'glTexSubImage3D',
    'glTranslate',
    'glTranslated',
    'glTranslatef',
    'glUniform1f',
    'glUniform3f',
    'glUniform4f',
    'glUniformMatrix4fv',
    'glUnmapBuffer',
    'glUseProgram',
    'glVertex',
    'glVertex2d',
    'glVertex2dv',
    'glVertex2f',
    'glVertex2fv',
    'glVertex2i',
    'glVertex2iv',
    'glVertex2s',
    'glVertex2sv',
    'glVertex3d',
    'glVertex3dv',
    'glVertex3f',
    'glVertex3fv',
    'glVertex3i',
    'glVertex3iv',
    'glVertex3s',
    'glVertex3sv',
    'glVertex4d',
    'glVertex4dv',
    'glVertex4f',
    'glVertex4fv',
    'glVertex4i',
    'glVertex4iv',
    'glVertex4s',
    'glVertex4sv',
    'glVertexAttribPointer',
    'glVertexPointer',
    'glVertexPointerd',
    'glVertexPointerf',
    'glVertexPointeri',
    'glVertexPointers',
    'glViewport',
    'glWindowPos2d',
    'glWindowPos2dv',
    'glWindowPos2f',
    'glWindowPos2fv',
    'glWindowPos2i',
    'glWindowPos2iv',
    'glWindowPos2s',
    'glWindowPos2sv',
    'glWindowPos3d',
    'glWindowPos3dv',
    'glWindowPos3f',
    'glWindowPos3fv',
    'glWindowPos3i',
    'glWindowPos3iv',
    'glWindowPos3s',
    'glWindowPos3sv',
    'gluBeginCurve',
    'gluBeginPolygon',
    'gluBeginSurface',
    'gluBeginTrim',
    'gluBuild1DMipmaps',
    'gluBuild2DMipmaps',
    'gluCylinder',
    'gluDeleteNurbsRenderer',
    'gluDeleteQuadric',
    'gluDeleteTess',
    'gluDisk',
    'gluEndCurve',
    'gluEndPolygon',
    'gluEndSurface',
    'gluEndTrim',
    'gluErrorString',
    'gluGetNurbsProperty',
    'gluGetTessProperty',
    'gluLoadSamplingMatrices',
    'gluLookAt',
    'gluNewNurbsRenderer',
    'gluNewQuadric',
    'gluNewTess',
    'gluNextContour',
    'gluNurbsCallback',
    'gluNurbsCallbackData',
    'gluNurbsCurve',
    'gluNurbsProperty',
    'gluNurbsSurface',
    'gluOrtho2D',
    'gluPartialDisk',
    'gluPerspective',
    'gluPickMatrix',
    'gluProject',
    'gluPwlCurve',
    'gluQuadricCallback',
    'gluQuadricDrawStyle',
    'gluQuadricNormals',
    'gluQuadricOrientation',
    'gluQuadricTexture',
    'gluScaleImage',
    'gluSphere',
    'gluTessBeginContour',
    'gluTessBeginPolygon',
    'gluTessCallback',
    'gluTessEndContour',
    'gluTessEndPolygon',
    'gluTessNormal',
    'gluTessProperty',
    'gluTessVertex',
    'gluUnProject',
    'gluUnProject4',
    'glutAddMenuEntry',
    'glutAddSubMenu',
    'glutAppStatusFunc',
    'glutAttachMenu',
    'glutBitmapCharacter',
    'glutBitmapHeight',
    'glutBitmapLength',
    'glutBitmapString',
    'glutBitmapWidth',
    'glutButtonBoxFunc',
    'glutChangeToMenuEntry',
    'glutChangeToSubMenu',
    'glutCheckLoop',
    'glutCloseFunc',
    'glutCopyColormap',
    'glutCreateMenu',
    'glutCreateSubWindow',
    'glutCreateWindow',
    'glutDestroyMenu',
    'glutDestroyWindow',
    'glutDetachMenu',
    'glutDeviceGet',
    'glutDialsFunc',
    'glutDisplayFunc',
    'glutEntryFunc',
    'glutEstablishOverlay',
    'glutExit',
    'glutExtensionSupported',
    'glutForceJoystickFunc',
    'glutFullScreen',
    'glutFullScreenToggle',
    'glutGet',
    'glutGetColor',
    'glutGetMenu',
    'glutGetModifiers',
    'glutGetProcAddress',
    'glutGetWindow',
    'glutHideOverlay',
    'glutHideWindow',
    'glutIconifyWindow',
    'glutIdleFunc',
    'glutIgnoreKeyRepeat',
    'glutInit',
    'glutInitContextFlags',
    'glutInitContextFunc',
    'glutInitContextProfile',
    'glutInitContextVersion',
    'glutInitDisplayMode',
    'glutInitDisplayString',
    'glutInitWindowPosition',
    'glutInitWindowSize',
    'glutJoystickFunc',
    'glutKeyboardFunc',
    'glutKeyboardUpFunc',
    'glutLayerGet',
    'glutLeaveFullScreen',
    'glutLeaveMainLoop',
    'glutMainLoop',
    'glutMainLoopEvent',
    'glutMenuStateFunc',
    'glutMenuStatusFunc',
    'glutMotionFunc',
    'glutMouseFunc',
    'glutMouseWheelFunc',
    'glutMultiButtonFunc',
    'glutMultiEntryFunc',
    'glutMultiMotionFunc',
    'glutMultiPassiveFunc',
    'glutOverlayDisplayFunc',
    'glutPassiveMotionFunc',
    'glutPopWindow',
    'glutPositionFunc',
    'glutPositionWindow',
    'glutPostOverlayRedisplay',
    'glutPostRedisplay',
    'glutPostWindowRedisplay',
    'glutPushWindow',
    'glutRemoveMenuItem',
    'glutRemoveOverlay',
    'glutReportErrors',
    'glutReshapeFunc',
    'glutReshapeWindow',
    'glutSetColor',
    'glutSetCursor',
    'glutSetIconTitle',
    'glutSetKeyRepeat',
    'glutSetMenu',
    'glutSetMenuFont',
    'glutSetOption',
    'glutSetWindow',
    'glutSetWindowTitle',
    'glutShowOverlay',
    'glutShowWindow',
    'glutSolidCone',
    'glutSolidCube',
    'glutSolidCylinder',
    'glutSolidDodecahedron',
    'glutSolidIcosahedron',
    'glutSolidOctahedron',
    'glutSolidRhombicDodecahedron',
    'glutSolidSierpinskiSponge',
    'glutSolidSphere',
    'glutSolidTeacup',
    'glutSolidTeapot',
    'glutSolidTeaspoon',
    'glutSolidTetrahedron',
    'glutSolidTorus',
    'glutSpaceballButtonFunc',
    'glutSpaceballMotionFunc',
    'glutSpaceballRotateFunc',
    'glutSpecialFunc',
    'glutSpecialUpFunc',
    'glutStrokeCharacter',
    'glutStrokeHeight',
    'glutStrokeLength',
    'glutStrokeLengthf',
    'glutStrokeString',
    'glutStrokeWidth',
    'glutStrokeWidthf',
    'glutSwapBuffers',
    'glutTabletButtonFunc',
    'glutTabletMotionFunc',
    'glutTimerFunc',
    'glutUseLayer',
    'glutVisibilityFunc',
    'glutWMCloseFunc',
    'glutWarpPointer',
    'glutWindowStatusFunc',
    'glutWireCone',
    'glutWireCube',
    'glutWireCylinder',
    'glutWireDodecahedron',
    'glutWireIcosahedron',
    'glutWireOctahedron',
    'glutWireRhombicDodecahedron',
    'glutWireSierpinskiSponge',
    'glutWireSphere',
    'glutWireTeapot',
    'glutWireTetrahedron',
    'glutWireTorus',
]

GLUT_3_2_CORE_PROFILE: int
GLUT_ACCUM: int
GLUT_ACTION_CONTINUE_EXECUTION: int
GLUT_ACTION_EXIT: int
GLUT_ACTION_GLUTMAINLOOP_RETURNS: int
GLUT_ACTION_ON_WINDOW_CLOSE: int
GLUT_ACTIVE_ALT: int
GLUT_ACTIVE_CTRL: int
GLUT_ACTIVE_SHIFT: int
GLUT_ACTIVE_SUPER: int
GLUT_ALLOW_DIRECT_CONTEXT: int
GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: int
GLUT_ALPHA: int
GLUT_API_VERSION: int
GLUT_APPSTATUS_PAUSE: int
GLUT_APPSTATUS_RESUME: int
GLUT_AUX: int
GLUT_AUX1: int
GLUT_AUX2: int
GLUT_AUX3: int
GLUT_AUX4: int
GLUT_BITMAP_8_BY_13: int
GLUT_BITMAP_9_BY_15: int
GLUT_BITMAP_HELVETICA_10: int
GLUT_BITMAP_HELVETICA_12: int
GLUT_BITMAP_HELVETICA_18: int
GLUT_BITMAP_TIMES_ROMAN_10: int
GLUT_BITMAP_TIMES_ROMAN_24: int
GLUT_BLUE: int
GLUT_BORDERLESS: int
GLUT_CAPTIONLESS: int
GLUT_COMPATIBILITY_PROFILE: int
GLUT_CORE_PROFILE: int
GLUT_CREATE_NEW_CONTEXT: int
GLUT_CURSOR_BOTTOM_LEFT_CORNER: int
GLUT_CURSOR_BOTTOM_RIGHT_CORNER: int
GLUT_CURSOR_BOTTOM_SIDE: int
GLUT_CURSOR_CROSSHAIR: int
GLUT_CURSOR_CYCLE: int
GLUT_CURSOR_DESTROY: int
GLUT_CURSOR_FULL_CROSSHAIR: int
GLUT_CURSOR_HELP: int
GLUT_CURSOR_INFO: int
GLUT_CURSOR_INHERIT: int
GLUT_CURSOR_LEFT_ARROW: int
GLUT_CURSOR_LEFT_RIGHT: int
GLUT_CURSOR_LEFT_SIDE: int
GLUT_CURSOR_NONE: int
GLUT_CURSOR_RIGHT_ARROW: int
GLUT_CURSOR_RIGHT_SIDE: int
GLUT_CURSOR_SPRAY: int
GLUT_CURSOR_TEXT: int
GLUT_CURSOR_TOP_LEFT_CORNER: int
GLUT_CURSOR_TOP_RIGHT_CORNER: int
GLUT_CURSOR_TOP_SIDE: int
GLUT_CURSOR_UP_DOWN: int
GLUT_CURSOR_WAIT: int
GLUT_DEBUG: int
GLUT_DEPTH: int
GLUT_DEVICE_IGNORE_KEY_REPEAT: int
GLUT_DEVICE_KEY_REPEAT: int
GLUT_DIRECT_RENDERING: int
GLUT_DISPLAY_MODE_POSSIBLE: int
GLUT_DOUBLE: int
GLUT_DOWN: int
GLUT_ELAPSED_TIME: int
GLUT_ENTERED: int
GLUT_FORCE_DIRECT_CONTEXT: int
GLUT_FORCE_INDIRECT_CONTEXT: int
GLUT_FORWARD_COMPATIBLE: int
GLUT_FULLY_COVERED: int
GLUT_FULLY_RETAINED: int
GLUT_FULL_SCREEN: int
GLUT_GAME_MODE_ACTIVE: int
GLUT_GAME_MODE_DISPLAY_CHANGED: int
GLUT_GAME_MODE_HEIGHT: int
GLUT_GAME_MODE_PIXEL_DEPTH: int
GLUT_GAME_MODE_POSSIBLE: int
GLUT_GAME_MODE_REFRESH_RATE: int
GLUT_GAME_MODE_WIDTH: int
GLUT_GEOMETRY_VISUALIZE_NORMALS: int
GLUT_GREEN: int
GLUT_GUARD_CALLBACKS: int
GLUT_HAS_DIAL_AND_BUTTON_BOX: int
GLUT_HAS_JOYSTICK: int
GLUT_HAS_KEYBOARD: int
GLUT_HAS_MOUSE: int
GLUT_HAS_MULTI: int
GLUT_HAS_OVERLAY: int
GLUT_HAS_SPACEBALL: int
GLUT_HAS_TABLET: int
GLUT_HIDDEN: int
GLUT_INDEX: int
GLUT_INIT_DISPLAY_MODE: int
GLUT_INIT_FLAGS: int
GLUT_INIT_MAJOR_VERSION: int
GLUT_INIT_MINOR_VERSION: int
GLUT_INIT_PROFILE: int
GLUT_INIT_STATE: int
GLUT_INIT_WINDOW_HEIGHT: int
GLUT_INIT_WINDOW_WIDTH: int
GLUT_INIT_WINDOW_X: int
GLUT_INIT_WINDOW_Y: int
GLUT_JOYSTICK_AXES: int
GLUT_JOYSTICK_BUTTONS: int
GLUT_JOYSTICK_BUTTON_A: int
GLUT_JOYSTICK_BUTTON_B: int
GLUT_JOYSTICK_BUTTON_C: int
GLUT_JOYSTICK_BUTTON_D: int
GLUT_JOYSTICK_POLL_RATE: int
GLUT_KEY_ALT_L: int
GLUT_KEY_ALT_R: int
GLUT_KEY_BEGIN: int
GLUT_KEY_CTRL_L: int
GLUT_KEY_CTRL_R: int
GLUT_KEY_DELETE: int
GLUT_KEY_DOWN: int
GLUT_KEY_END: int
GLUT_KEY_F1: int
GLUT_KEY_F10: int
GLUT_KEY_F11: int
GLUT_KEY_F12: int
GLUT_KEY_F2: int
GLUT_KEY_F3: int
GLUT_KEY_F4: int
GLUT_KEY_F5: int
GLUT_KEY_F6: int
GLUT_KEY_F7: int
GLUT_KEY_F8: int
GLUT_KEY_F9: int
GLUT_KEY_HOME: int
GLUT_KEY_INSERT: int
GLUT_KEY_LEFT: int
GLUT_KEY_NUM_LOCK: int
GLUT_KEY_PAGE_DOWN: int
GLUT_KEY_PAGE_UP: int
GLUT_KEY_REPEAT_DEFAULT: int
GLUT_KEY_REPEAT_OFF: int
GLUT_KEY_REPEAT_ON: int
GLUT_KEY_RIGHT: int
GLUT_KEY_SHIFT_L: int
GLUT_KEY_SHIFT_R: int
GLUT_KEY_SUPER_L: int
GLUT_KEY_SUPER_R: int
GLUT_KEY_UP: int
GLUT_LAYER_IN_USE: int
GLUT_LEFT: int
GLUT_LEFT_BUTTON: int
GLUT_LUMINANCE: int
GLUT_MENU_IN_USE: int
GLUT_MENU_NOT_IN_USE: int
GLUT_MENU_NUM_ITEMS: int
GLUT_MIDDLE_BUTTON: int
GLUT_MULTISAMPLE: int
GLUT_NORMAL: int
GLUT_NORMAL_DAMAGED: int
GLUT_NOT_VISIBLE: int
GLUT_NO_RECOVERY: int
GLUT_NUM_BUTTON_BOX_BUTTONS: int
GLUT_NUM_DIALS: int
GLUT_NUM_MOUSE_BUTTONS: int
GLUT_NUM_SPACEBALL_BUTTONS: int
GLUT_NUM_TABLET_BUTTONS: int
GLUT_OVERLAY: int
GLUT_OVERLAY_DAMAGED: int
GLUT_OVERLAY_POSSIBLE: int
GLUT_OWNS_JOYSTICK: int
GLUT_PARTIALLY_RETAINED: int
GLUT_RED: int
GLUT_RENDERING_CONTEXT: int
GLUT_RGB: int
GLUT_RGBA: int
GLUT_RIGHT_BUTTON: int
GLUT_SCREEN_HEIGHT: int
GLUT_SCREEN_HEIGHT_MM: int
GLUT_SCREEN_WIDTH: int
GLUT_SCREEN_WIDTH_MM: int
GLUT_SINGLE: int
GLUT_SKIP_STALE_MOTION_EVENTS: int
GLUT_SPACEBALL_BUTTON_A: int
GLUT_SPACEBALL_BUTTON_B: int
GLUT_SPACEBALL_BUTTON_C: int
GLUT_SPACEBALL_BUTTON_D: int
GLUT_SPACEBALL_BUTTON_E: int
GLUT_SRGB: int
GLUT_STENCIL: int
GLUT_STEREO: int
GLUT_STROKE_FONT_DRAW_JOIN_DOTS: int
GLUT_STROKE_MONO_ROMAN: int
GLUT_STROKE_ROMAN: int
GLUT_TRANSPARENT_INDEX: int
GLUT_TRY_DIRECT_CONTEXT: int
GLUT_UP: int
GLUT_USE_CURRENT_CONTEXT: int
GLUT_VERSION: int
GLUT_VIDEO_RESIZE_HEIGHT: int
GLUT_VIDEO_RESIZE_HEIGHT_DELTA: int
GLUT_VIDEO_RESIZE_IN_USE: int
GLUT_VIDEO_RESIZE_POSSIBLE: int
GLUT_VIDEO_RESIZE_WIDTH: int
GLUT_VIDEO_RESIZE_WIDTH_DELTA: int
GLUT_VIDEO_RESIZE_X: int
GLUT_VIDEO_RESIZE_X_DELTA: int
GLUT_VIDEO_RESIZE_Y: int
GLUT_VIDEO_RESIZE_Y_DELTA: int
GLUT_VISIBLE: int
GLUT_WINDOW_ACCUM_ALPHA_SIZE: int
GLUT_WINDOW_ACCUM_BLUE_SIZE: int
GLUT_WINDOW_ACCUM_GREEN_SIZE: int
GLUT_WINDOW_ACCUM_RED_SIZE: int
GLUT_WINDOW_ALPHA_SIZE: int
GLUT_WINDOW_BLUE_SIZE: int
GLUT_WINDOW_BORDER_HEIGHT: int
GLUT_WINDOW_BORDER_WIDTH: int
GLUT_WINDOW_BUFFER_SIZE: int
GLUT_WINDOW_COLORMAP_SIZE: int
GLUT_WINDOW_CURSOR: int
GLUT_WINDOW_DEPTH_SIZE: int
GLUT_WINDOW_DOUBLEBUFFER: int
GLUT_WINDOW_FORMAT_ID: int
GLUT_WINDOW_GREEN_SIZE: int
GLUT_WINDOW_HEADER_HEIGHT: int
GLUT_WINDOW_HEIGHT: int
GLUT_WINDOW_NUM_CHILDREN: int
GLUT_WINDOW_NUM_SAMPLES: int
GLUT_WINDOW_PARENT: int
GLUT_WINDOW_RED_SIZE: int
GLUT_WINDOW_RGBA: int
GLUT_WINDOW_SRGB: int
GLUT_WINDOW_STENCIL_SIZE: int
GLUT_WINDOW_STEREO: int
GLUT_WINDOW_WIDTH: int
GLUT_WINDOW_X: int
GLUT_WINDOW_Y: int
GLUT_XLIB_IMPLEMENTATION: int
GLU_AUTO_LOAD_MATRIX: int
GLU_BEGIN: int
GLU_CCW: int
GLU_CULLING: int
GLU_CW: int
GLU_DISPLAY_MODE: int
GLU_DOMAIN_DISTANCE: int
GLU_EDGE_FLAG: int
GLU_END: int
GLU_ERROR: int
GLU_EXTERIOR: int
GLU_FILL: int
GLU_FLAT: int
GLU_INSIDE: int
GLU_INTERIOR: int
GLU_INVALID_ENUM: int
GLU_INVALID_VALUE: int
GLU_LINE: int
GLU_MAP1_TRIM_2: int
GLU_MAP1_TRIM_3: int
GLU_NONE: int
GLU_NURBS_BEGIN: int
GLU_NURBS_BEGIN_DATA: int
GLU_NURBS_COLOR: int
GLU_NURBS_COLOR_DATA: int
GLU_NURBS_END: int
GLU_NURBS_END_DATA: int
GLU_NURBS_ERROR: int
GLU_NURBS_ERROR1: int
GLU_NURBS_ERROR10: int
GLU_NURBS_ERROR11: int
GLU_NURBS_ERROR12: int
GLU_NURBS_ERROR13: int
GLU_NURBS_ERROR14: int
GLU_NURBS_ERROR15: int
GLU_NURBS_ERROR16: int
GLU_NURBS_ERROR17: int
GLU_NURBS_ERROR18: int
GLU_NURBS_ERROR19: int
GLU_NURBS_ERROR2: int
GLU_NURBS_ERROR20: int
GLU_NURBS_ERROR21: int
GLU_NURBS_ERROR22: int
GLU_NURBS_ERROR23: int
GLU_NURBS_ERROR24: int
GLU_NURBS_ERROR25: int
GLU_NURBS_ERROR26: int
GLU_NURBS_ERROR27: int
GLU_NURBS_ERROR28: int
GLU_NURBS_ERROR29: int
GLU_NURBS_ERROR3: int
GLU_NURBS_ERROR30: int
GLU_NURBS_ERROR31: int
GLU_NURBS_ERROR32: int
GLU_NURBS_ERROR33: int
GLU_NURBS_ERROR34: int
GLU_NURBS_ERROR35: int
GLU_NURBS_ERROR36: int
GLU_NURBS_ERROR37: int
GLU_NURBS_ERROR4: int
GLU_NURBS_ERROR5: int
GLU_NURBS_ERROR6: int
GLU_NURBS_ERROR7: int
GLU_NURBS_ERROR8: int
GLU_NURBS_ERROR9: int
GLU_NURBS_MODE: int
GLU_NURBS_NORMAL: int
GLU_NURBS_NORMAL_DATA: int
GLU_NURBS_RENDERER: int
GLU_NURBS_TESSELLATOR: int
GLU_NURBS_TEXTURE_COORD: int
GLU_NURBS_TEXTURE_COORD_DATA: int
GLU_NURBS_VERTEX: int
GLU_NURBS_VERTEX_DATA: int
GLU_OBJECT_PARAMETRIC_ERROR: int
GLU_OBJECT_PATH_LENGTH: int
GLU_OUTLINE_PATCH: int
GLU_OUTLINE_POLYGON: int
GLU_OUTSIDE: int
GLU_OUT_OF_MEMORY: int
GLU_PARAMETRIC_ERROR: int
GLU_PARAMETRIC_TOLERANCE: int
GLU_PATH_LENGTH: int
GLU_POINT: int
GLU_SAMPLING_METHOD: int
GLU_SAMPLING_TOLERANCE: int
GLU_SILHOUETTE: int
GLU_SMOOTH: int
GLU_TESS_BEGIN: int
GLU_TESS_BEGIN_DATA: int
GLU_TESS_BOUNDARY_ONLY: int
GLU_TESS_COMBINE: int
GLU_TESS_COMBINE_DATA: int
GLU_TESS_COORD_TOO_LARGE: int
GLU_TESS_EDGE_FLAG: int
GLU_TESS_EDGE_FLAG_DATA: int
GLU_TESS_END: int
GLU_TESS_END_DATA: int
GLU_TESS_ERROR: int
GLU_TESS_ERROR_DATA: int
GLU_TESS_MAX_COORD: float
GLU_TESS_MISSING_BEGIN_CONTOUR: int
GLU_TESS_MISSING_BEGIN_POLYGON: int
GLU_TESS_MISSING_END_CONTOUR: int
GLU_TESS_MISSING_END_POLYGON: int
GLU_TESS_NEED_COMBINE_CALLBACK: int
GLU_TESS_TOLERANCE: int
GLU_TESS_VERTEX: int
GLU_TESS_VERTEX_DATA: int
GLU_TESS_WINDING_ABS_GEQ_TWO: int
GLU_TESS_WINDING_NEGATIVE: int
GLU_TESS_WINDING_NONZERO: int
GLU_TESS_WINDING_ODD: int
GLU_TESS_WINDING_POSITIVE: int
GLU_TESS_WINDING_RULE: int
GLU_UNKNOWN: int
GLU_U_STEP: int
GLU_VERTEX: int
GLU_V_STEP: int
GL_2D: int
GL_3D: int
GL_3D_COLOR: int
GL_3D_COLOR_TEXTURE: int
GL_4D_COLOR_TEXTURE: int
GL_ACCUM: int
GL_ACCUM_ALPHA_BITS: int
GL_ACCUM_BLUE_BITS: int
GL_ACCUM_BUFFER_BIT: int
GL_ACCUM_CLEAR_VALUE: int
GL_ACCUM_GREEN_BITS: int
GL_ACCUM_RED_BITS: int
GL_ACTIVE_STENCIL_FACE_EXT: int
GL_ACTIVE_TEXTURE: int
GL_ADD: int
GL_ADD_SIGNED: int
GL_ALIASED_LINE_WIDTH_RANGE: int
GL_ALIASED_POINT_SIZE_RANGE: int
GL_ALL_ATTRIB_BITS: int
GL_ALPHA: int
GL_ALPHA12: int
GL_ALPHA16: int
GL_ALPHA4: int
GL_ALPHA8: int
GL_ALPHA_BIAS: int
GL_ALPHA_BITS: int
GL_ALPHA_SCALE: int
GL_ALPHA_TEST: int
GL_ALPHA_TEST_FUNC: int
GL_ALPHA_TEST_REF: int
GL_ALWAYS: int
GL_AMBIENT: int
GL_AMBIENT_AND_DIFFUSE: int
GL_AND: int
GL_AND_INVERTED: int
GL_AND_REVERSE: int
GL_ARRAY_BUFFER: int
GL_ARRAY_BUFFER_BINDING: int
GL_ATTRIB_STACK_DEPTH: int
GL_AUTO_NORMAL: int
GL_AUX0: int
GL_AUX1: int
GL_AUX2: int
GL_AUX3: int
GL_AUX_BUFFERS: int
GL_BACK: int
GL_BACK_LEFT: int
GL_BACK_RIGHT: int
GL_BGR: int
GL_BGRA: int
GL_BITMAP: int
GL_BITMAP_TOKEN: int
GL_BLEND: int
GL_BLEND_COLOR: int
GL_BLEND_DST: int
GL_BLEND_DST_ALPHA: int
GL_BLEND_DST_RGB: int
GL_BLEND_EQUATION: int
GL_BLEND_EQUATION_ALPHA: int
GL_BLEND_EQUATION_RGB: int
GL_BLEND_SRC: int
GL_BLEND_SRC_ALPHA: int
GL_BLEND_SRC_RGB: int
GL_BLUE: int
GL_BLUE_BIAS: int
GL_BLUE_BITS: int
GL_BLUE_SCALE: int
GL_BUFFER_ACCESS: int
GL_BUFFER_MAPPED: int
GL_BUFFER_MAP_POINTER: int
GL_BUFFER_SIZE: int
GL_BUFFER_USAGE: int
GL_BYTE: int
GL_C3F_V3F: int
GL_C4F_N3F_V3F: int
GL_C4UB_V2F: int
GL_C4UB_V3F: int
GL_CCW: int
GL_CLAMP: int
GL_CLAMP_TO_BORDER: int
GL_CLAMP_TO_EDGE: int
GL_CLEAR: int
GL_CLIENT_ACTIVE_TEXTURE: int
GL_CLIENT_ALL_ATTRIB_BITS: int
GL_CLIENT_ATTRIB_STACK_DEPTH: int
GL_CLIENT_PIXEL_STORE_BIT: int
GL_CLIENT_VERTEX_ARRAY_BIT: int
GL_CLIP_PLANE0: int
GL_CLIP_PLANE1: int
GL_CLIP_PLANE2: int
GL_CLIP_PLANE3: int
GL_CLIP_PLANE4: int
GL_CLIP_PLANE5: int
GL_COEFF: int
GL_COLOR: int
GL_COLOR_ARRAY: int
GL_COLOR_ARRAY_BUFFER_BINDING: int
GL_COLOR_ARRAY_POINTER: int
GL_COLOR_ARRAY_SIZE: int
GL_COLOR_ARRAY_STRIDE: int
GL_COLOR_ARRAY_TYPE: int
GL_COLOR_BUFFER_BIT: int
GL_COLOR_CLEAR_VALUE: int
GL_COLOR_INDEX: int
GL_COLOR_INDEXES: int
GL_COLOR_LOGIC_OP: int
GL_COLOR_MATERIAL: int
GL_COLOR_MATERIAL_FACE: int
GL_COLOR_MATERIAL_PARAMETER: int
GL_COLOR_SUM: int
GL_COLOR_WRITEMASK: int
GL_COMBINE: int
GL_COMBINE_ALPHA: int
GL_COMBINE_RGB: int
GL_COMPARE_R_TO_TEXTURE: int
GL_COMPILE: int
GL_COMPILE_AND_EXECUTE: int
GL_CONSTANT: int
GL_CONSTANT_ALPHA: int
GL_CONSTANT_ATTENUATION: int
GL_CONSTANT_COLOR: int
GL_COPY: int
GL_COPY_INVERTED: int
GL_COPY_PIXEL_TOKEN: int
GL_CULL_FACE: int
GL_CULL_FACE_MODE: int
GL_CURRENT_BIT: int
GL_CURRENT_COLOR: int
GL_CURRENT_FOG_COORD: int
GL_CURRENT_FOG_COORDINATE: int
GL_CURRENT_FOG_COORDINATE_EXT: int
GL_CURRENT_NORMAL: int
GL_CURRENT_PROGRAM: int
GL_CURRENT_RASTER_COLOR: int
GL_CURRENT_RASTER_DISTANCE: int
GL_CURRENT_RASTER_INDEX: int
GL_CURRENT_RASTER_POSITION: int
GL_CURRENT_RASTER_POSITION_VALID: int
GL_CURRENT_RASTER_SECONDARY_COLOR: int
GL_CURRENT_RASTER_TEXTURE_COORDS: int
GL_CURRENT_TEXTURE_COORDS: int
GL_CW: int
GL_DECAL: int
GL_DECR: int
GL_DECR_WRAP: int
GL_DEPTH: int
GL_DEPTH_BIAS: int
GL_DEPTH_BITS: int
GL_DEPTH_BUFFER_BIT: int
GL_DEPTH_CLEAR_VALUE: int
GL_DEPTH_COMPONENT: int
GL_DEPTH_COMPONENT16: int
GL_DEPTH_COMPONENT24: int
GL_DEPTH_COMPONENT32: int
GL_DEPTH_FUNC: int
GL_DEPTH_RANGE: int
GL_DEPTH_SCALE: int
GL_DEPTH_TEST: int
GL_DEPTH_TEXTURE_MODE: int
GL_DEPTH_WRITEMASK: int
GL_DIFFUSE: int
GL_DITHER: int
GL_DOMAIN: int
GL_DONT_CARE: int
GL_DOT3_RGB: int
GL_DOT3_RGBA: int
GL_DOUBLE: int
GL_DOUBLEBUFFER: int
GL_DRAW_BUFFER: int
GL_DRAW_PIXEL_TOKEN: int
GL_DST_ALPHA: int
GL_DST_COLOR: int
GL_DYNAMIC_COPY: int
GL_DYNAMIC_DRAW: int
GL_DYNAMIC_READ: int
GL_EDGE_FLAG: int
GL_EDGE_FLAG_ARRAY: int
GL_ELEMENT_ARRAY_BUFFER: int
GL_ELEMENT_ARRAY_BUFFER_BINDING: int
GL_EMISSION: int
GL_ENABLE_BIT: int
GL_EQUAL: int
GL_EQUIV: int
GL_EVAL_BIT: int
GL_EXP: int
GL_EXP2: int
GL_EXTENSIONS: int
GL_EYE_LINEAR: int
GL_EYE_PLANE: int
GL_FALSE: int
GL_FASTEST: int
GL_FEEDBACK: int
GL_FEEDBACK_BUFFER_POINTER: int
GL_FEEDBACK_BUFFER_SIZE: int
GL_FEEDBACK_BUFFER_TYPE: int
GL_FILL: int
GL_FIRST_VERTEX_CONVENTION: int
GL_FLAT: int
GL_FLOAT: int
GL_FOG: int
GL_FOG_BIT: int
GL_FOG_COLOR: int
GL_FOG_COORD: int
GL_FOG_COORDINATE: int
GL_FOG_COORDINATE_ARRAY: int
GL_FOG_COORDINATE_ARRAY_EXT: int
GL_FOG_COORDINATE_ARRAY_POINTER: int
GL_FOG_COORDINATE_ARRAY_STRIDE: int
GL_FOG_COORDINATE_ARRAY_TYPE: int
GL_FOG_COORDINATE_EXT: int
GL_FOG_COORDINATE_SOURCE: int
GL_FOG_COORDINATE_SOURCE_EXT: int
GL_FOG_COORD_ARRAY: int
GL_FOG_COORD_ARRAY_POINTER: int
GL_FOG_COORD_ARRAY_STRIDE: int
GL_FOG_COORD_ARRAY_TYPE: int
GL_FOG_COORD_SRC: int
GL_FOG_DENSITY: int
GL_FOG_END: int
GL_FOG_HINT: int
GL_FOG_INDEX: int
GL_FOG_MODE: int
GL_FOG_START: int
GL_FRAGMENT_DEPTH: int
GL_FRAGMENT_DEPTH_EXT: int
GL_FRAGMENT_PROGRAM_ARB: int
GL_FRAGMENT_SHADER_DERIVATIVE_HINT: int
GL_FRONT: int
GL_FRONT_AND_BACK: int
GL_FRONT_FACE: int
GL_FRONT_LEFT: int
GL_FRONT_RIGHT: int
GL_FUNC_ADD: int
GL_FUNC_REVERSE_SUBTRACT: int
GL_FUNC_SUBTRACT: int
GL_GENERATE_MIPMAP: int
GL_GENERATE_MIPMAP_HINT: int
GL_GEQUAL: int
GL_GREATER: int
GL_GREEN: int
GL_GREEN_BIAS: int
GL_GREEN_BITS: int
GL_GREEN_SCALE: int
GL_HINT_BIT: int
GL_INCR: int
GL_INCR_WRAP: int
GL_INDEX_ARRAY: int
GL_INDEX_LOGIC_OP: int
GL_INDEX_MODE: int
GL_INDEX_OFFSET: int
GL_INDEX_SHIFT: int
GL_INT: int
GL_INTENSITY: int
GL_INTENSITY12: int
GL_INTENSITY16: int
GL_INTENSITY4: int
GL_INTENSITY8: int
GL_INTERPOLATE: int
GL_INVALID_ENUM: int
GL_INVALID_OPERATION: int
GL_INVALID_VALUE: int
GL_INVERT: int
GL_KEEP: int
GL_LAST_VERTEX_CONVENTION: int
GL_LEFT: int
GL_LEQUAL: int
GL_LESS: int
GL_LIGHT0: int
GL_LIGHT1: int
GL_LIGHT2: int
GL_LIGHT3: int
GL_LIGHT4: int
GL_LIGHT5: int
GL_LIGHT6: int
GL_LIGHT7: int
GL_LIGHTING: int
GL_LIGHTING_BIT: int
GL_LIGHT_MODEL_AMBIENT: int
GL_LIGHT_MODEL_COLOR_CONTROL: int
GL_LIGHT_MODEL_LOCAL_VIEWER: int
GL_LIGHT_MODEL_TWO_SIDE: int
GL_LINE: int
GL_LINEAR: int
GL_LINEAR_ATTENUATION: int
GL_LINEAR_MIPMAP_LINEAR: int
GL_LINEAR_MIPMAP_NEAREST: int
GL_LINES: int
GL_LINE_BIT: int
GL_LINE_LOOP: int
GL_LINE_RESET_TOKEN: int
GL_LINE_SMOOTH: int
GL_LINE_SMOOTH_HINT: int
GL_LINE_STIPPLE: int
GL_LINE_STIPPLE_PATTERN: int
GL_LINE_STIPPLE_REPEAT: int
GL_LINE_STRIP: int
GL_LINE_TOKEN: int
GL_LINE_WIDTH: int
GL_LINE_WIDTH_GRANULARITY: int
GL_LINE_WIDTH_RANGE: int
GL_LIST_BASE: int
GL_LIST_BIT: int
GL_LIST_INDEX: int
GL_LIST_MODE: int
GL_LOAD: int
GL_LOGIC_OP_MODE: int
GL_LUMINANCE: int
GL_LUMINANCE12: int
GL_LUMINANCE12_ALPHA12: int
GL_LUMINANCE12_ALPHA4: int
GL_LUMINANCE16: int
GL_LUMINANCE16_ALPHA16: int
GL_LUMINANCE4: int
GL_LUMINANCE4_ALPHA4: int
GL_LUMINANCE6_ALPHA2: int
GL_LUMINANCE8: int
GL_LUMINANCE8_ALPHA8: int
GL_LUMINANCE_ALPHA: int
GL_MAP1_COLOR_4: int
GL_MAP1_GRID_DOMAIN: int
GL_MAP1_GRID_SEGMENTS: int
GL_MAP1_INDEX: int
GL_MAP1_NORMAL: int
GL_MAP1_TEXTURE_COORD_1: int
GL_MAP1_TEXTURE_COORD_2: int
GL_MAP1_TEXTURE_COORD_3: int
GL_MAP1_TEXTURE_COORD_4: int
GL_MAP1_VERTEX_3: int
GL_MAP1_VERTEX_4: int
GL_MAP2_COLOR_4: int
GL_MAP2_GRID_DOMAIN: int
GL_MAP2_GRID_SEGMENTS: int
GL_MAP2_INDEX: int
GL_MAP2_NORMAL: int
GL_MAP2_TEXTURE_COORD_1: int
GL_MAP2_TEXTURE_COORD_2: int
GL_MAP2_TEXTURE_COORD_3: int
GL_MAP2_TEXTURE_COORD_4: int
GL_MAP2_VERTEX_3: int
GL_MAP2_VERTEX_4: int
GL_MAP_COLOR: int
GL_MAP_STENCIL: int
GL_MATRIX_MODE: int
GL_MAX: int
GL_MAX_3D_TEXTURE_SIZE: int
GL_MAX_ATTRIB_STACK_DEPTH: int
GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: int
GL_MAX_CLIP_PLANES: int
GL_MAX_CUBE_MAP_TEXTURE_SIZE: int
GL_MAX_ELEMENTS_INDICES: int
GL_MAX_ELEMENTS_VERTICES: int
GL_MAX_EVAL_ORDER: int
GL_MAX_LIGHTS: int
GL_MAX_LIST_NESTING: int
GL_MAX_MODELVIEW_STACK_DEPTH: int
GL_MAX_NAME_STACK_DEPTH: int
GL_MAX_PIXEL_MAP_TABLE: int
GL_MAX_PROJECTION_STACK_DEPTH: int
GL_MAX_SAMPLES: int
GL_MAX_TEXTURE_LOD_BIAS: int
GL_MAX_TEXTURE_SIZE: int
GL_MAX_TEXTURE_STACK_DEPTH: int
GL_MAX_TEXTURE_UNITS: int
GL_MAX_VIEWPORT_DIMS: int
GL_MIN: int
GL_MIRRORED_REPEAT: int
GL_MODELVIEW: int
GL_MODELVIEW_MATRIX: int
GL_MODELVIEW_STACK_DEPTH: int
GL_MODULATE: int
GL_MULT: int
GL_MULTISAMPLE: int
GL_MULTISAMPLE_BIT: int
GL_N3F_V3F: int
GL_NAME_STACK_DEPTH: int
GL_NAND: int
GL_NEAREST: int
GL_NEAREST_MIPMAP_LINEAR: int
GL_NEAREST_MIPMAP_NEAREST: int
GL_NEVER: int
GL_NICEST: int
GL_NONE: int
GL_NOOP: int
GL_NOR: int
GL_NORMALIZE: int
GL_NORMAL_ARRAY: int
GL_NORMAL_ARRAY_BUFFER_BINDING: int
GL_NORMAL_ARRAY_POINTER: int
GL_NORMAL_ARRAY_STRIDE: int
GL_NORMAL_ARRAY_TYPE: int
GL_NORMAL_MAP: int
GL_NOTEQUAL: int
GL_NO_ERROR: int
GL_OBJECT_LINEAR: int
GL_OBJECT_PLANE: int
GL_ONE: int
GL_ONE_MINUS_CONSTANT_ALPHA: int
GL_ONE_MINUS_CONSTANT_COLOR: int
GL_ONE_MINUS_DST_ALPHA: int
GL_ONE_MINUS_DST_COLOR: int
GL_ONE_MINUS_SRC_ALPHA: int
GL_ONE_MINUS_SRC_COLOR: int
GL_OPERAND0_ALPHA: int
GL_OPERAND0_RGB: int
GL_OPERAND1_ALPHA: int
GL_OPERAND1_RGB: int
GL_OPERAND2_ALPHA: int
GL_OPERAND2_RGB: int
GL_OR: int
GL_ORDER: int
GL_OR_INVERTED: int
GL_OR_REVERSE: int
GL_OUT_OF_MEMORY: int
GL_PACK_ALIGNMENT: int
GL_PACK_LSB_FIRST: int
GL_PACK_ROW_LENGTH: int
GL_PACK_SKIP_PIXELS: int
GL_PACK_SKIP_ROWS: int
GL_PACK_SWAP_BYTES: int
GL_PASS_THROUGH_TOKEN: int
GL_PERSPECTIVE_CORRECTION_HINT: int
GL_PHONG_HINT_WIN: int
GL_PHONG_WIN: int
GL_PIXEL_MAP_A_TO_A: int
GL_PIXEL_MAP_A_TO_A_SIZE: int
GL_PIXEL_MAP_B_TO_B: int
GL_PIXEL_MAP_B_TO_B_SIZE: int
GL_PIXEL_MAP_G_TO_G: int
GL_PIXEL_MAP_G_TO_G_SIZE: int
GL_PIXEL_MAP_I_TO_A: int
GL_PIXEL_MAP_I_TO_A_SIZE: int
GL_PIXEL_MAP_I_TO_B: int
GL_PIXEL_MAP_I_TO_B_SIZE: int
GL_PIXEL_MAP_I_TO_G: int
GL_PIXEL_MAP_I_TO_G_SIZE: int
GL_PIXEL_MAP_I_TO_I: int
GL_PIXEL_MAP_I_TO_I_SIZE: int
GL_PIXEL_MAP_I_TO_R: int
GL_PIXEL_MAP_I_TO_R_SIZE: int
GL_PIXEL_MAP_R_TO_R: int
GL_PIXEL_MAP_R_TO_R_SIZE: int
GL_PIXEL_MAP_S_TO_S: int
GL_PIXEL_MAP_S_TO_S_SIZE: int
GL_PIXEL_MODE_BIT: int
GL_POINT: int
GL_POINTS: int
GL_POINT_BIT: int
GL_POINT_SIZE: int
GL_POINT_SIZE_GRANULARITY: int
GL_POINT_SIZE_RANGE: int
GL_POINT_SMOOTH: int
GL_POINT_SMOOTH_HINT: int
GL_POINT_TOKEN: int
GL_POLYGON: int
GL_POLYGON_BIT: int
GL_POLYGON_MODE: int
GL_POLYGON_OFFSET_FACTOR: int
GL_POLYGON_OFFSET_FILL: int
GL_POLYGON_OFFSET_LINE: int
GL_POLYGON_OFFSET_POINT: int
GL_POLYGON_OFFSET_UNITS: int
GL_POLYGON_SMOOTH: int
GL_POLYGON_SMOOTH_HINT: int
GL_POLYGON_STIPPLE: int
GL_POLYGON_STIPPLE_BIT: int
GL_POLYGON_TOKEN: int
GL_POSITION: int
GL_PREVIOUS: int
GL_PRIMARY_COLOR: int
GL_PROGRAM_POINT_SIZE: int
GL_PROJECTION: int
GL_PROJECTION_MATRIX: int
GL_PROJECTION_STACK_DEPTH: int
GL_PROVOKING_VERTEX: int
GL_PROXY_TEXTURE_1D: int
GL_PROXY_TEXTURE_2D: int
GL_Q: int
GL_QUADRATIC_ATTENUATION: int
GL_QUADS: int
GL_QUAD_STRIP: int
GL_R: int
GL_R3_G3_B2: int
GL_READ_BUFFER: int
GL_READ_ONLY: int
GL_READ_WRITE: int
GL_RED: int
GL_RED_BIAS: int
GL_RED_BITS: int
GL_RED_SCALE: int
GL_REFLECTION_MAP: int
GL_RENDER: int
GL_RENDERER: int
GL_RENDER_MODE: int
GL_REPEAT: int
GL_REPLACE: int
GL_RESCALE_NORMAL: int
GL_RETURN: int
GL_RGB: int
GL_RGB10: int
GL_RGB10_A2: int
GL_RGB12: int
GL_RGB16: int
GL_RGB32F: int
GL_RGB4: int
GL_RGB5: int
GL_RGB5_A1: int
GL_RGB8: int
GL_RGBA: int
GL_RGBA12: int
GL_RGBA16: int
GL_RGBA2: int
GL_RGBA32F: int
GL_RGBA4: int
GL_RGBA8: int
GL_RGBA_MODE: int
GL_RGB_SCALE: int
GL_RIGHT: int
GL_S: int
GL_SAMPLES: int
GL_SAMPLE_ALPHA_TO_COVERAGE: int
GL_SAMPLE_ALPHA_TO_ONE: int
GL_SAMPLE_BUFFERS: int
GL_SAMPLE_COVERAGE: int
GL_SAMPLE_COVERAGE_INVERT: int
GL_SAMPLE_COVERAGE_VALUE: int
GL_SCISSOR_BIT: int
GL_SCISSOR_BOX: int
GL_SCISSOR_TEST: int
GL_SELECT: int
GL_SELECTION_BUFFER_SIZE: int
GL_SEPARATE_SPECULAR_COLOR: int
GL_SET: int
GL_SHADE_MODEL: int
GL_SHADING_LANGUAGE_VERSION: int
GL_SHININESS: int
GL_SHORT: int
GL_SINGLE_COLOR: int
GL_SMOOTH: int
GL_SOURCE0_ALPHA: int
GL_SOURCE0_RGB: int
GL_SOURCE1_ALPHA: int
GL_SOURCE1_RGB: int
GL_SOURCE2_ALPHA: int
GL_SOURCE2_RGB: int
GL_SPECULAR: int
GL_SPHERE_MAP: int
GL_SPOT_CUTOFF: int
GL_SPOT_DIRECTION: int
GL_SPOT_EXPONENT: int
GL_SRC0_ALPHA: int
GL_SRC0_RGB: int
GL_SRC1_ALPHA: int
GL_SRC1_RGB: int
GL_SRC2_ALPHA: int
GL_SRC2_RGB: int
GL_SRC_ALPHA: int
GL_SRC_ALPHA_SATURATE: int
GL_SRC_COLOR: int
GL_STACK_OVERFLOW: int
GL_STACK_UNDERFLOW: int
GL_STATIC_COPY: int
GL_STATIC_DRAW: int
GL_STATIC_READ: int
GL_STENCIL: int
GL_STENCIL_BACK_FAIL: int
GL_STENCIL_BACK_FUNC: int
GL_STENCIL_BACK_PASS_DEPTH_FAIL: int
GL_STENCIL_BACK_PASS_DEPTH_PASS: int
GL_STENCIL_BACK_REF: int
GL_STENCIL_BACK_VALUE_MASK: int
GL_STENCIL_BACK_WRITEMASK: int
GL_STENCIL_BITS: int
GL_STENCIL_BUFFER_BIT: int
GL_STENCIL_CLEAR_VALUE: int
GL_STENCIL_FAIL: int
GL_STENCIL_FUNC: int
GL_STENCIL_INDEX: int
GL_STENCIL_PASS_DEPTH_FAIL: int
GL_STENCIL_PASS_DEPTH_PASS: int
GL_STENCIL_REF: int
GL_STENCIL_TEST: int
GL_STENCIL_TEST_TWO_SIDE_EXT: int
GL_STENCIL_VALUE_MASK: int
GL_STENCIL_WRITEMASK: int
GL_STEREO: int
GL_STREAM_COPY: int
GL_STREAM_DRAW: int
GL_STREAM_READ: int
GL_SUBPIXEL_BITS: int
GL_SUBTRACT: int
GL_T: int
GL_T2F_C3F_V3F: int
GL_T2F_C4F_N3F_V3F: int
GL_T2F_C4UB_V3F: int
GL_T2F_N3F_V3F: int
GL_T2F_V3F: int
GL_T4F_C4F_N3F_V4F: int
GL_T4F_V4F: int
GL_TEXTURE: int
GL_TEXTURE0: int
GL_TEXTURE1: int
GL_TEXTURE2: int
GL_TEXTURE3: int
GL_TEXTURE_1D: int
GL_TEXTURE_2D: int
GL_TEXTURE_3D: int
GL_TEXTURE_ALPHA_SIZE: int
GL_TEXTURE_BASE_LEVEL: int
GL_TEXTURE_BINDING_1D: int
GL_TEXTURE_BINDING_2D: int
GL_TEXTURE_BINDING_3D: int
GL_TEXTURE_BINDING_CUBE_MAP: int
GL_TEXTURE_BIT: int
GL_TEXTURE_BLUE_SIZE: int
GL_TEXTURE_BORDER: int
GL_TEXTURE_BORDER_COLOR: int
GL_TEXTURE_COMPARE_FUNC: int
GL_TEXTURE_COMPARE_MODE: int
GL_TEXTURE_COMPONENTS: int
GL_TEXTURE_COMPRESSION_HINT: int
GL_TEXTURE_COORD_ARRAY: int
GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: int
GL_TEXTURE_COORD_ARRAY_POINTER: int
GL_TEXTURE_COORD_ARRAY_SIZE: int
GL_TEXTURE_COORD_ARRAY_STRIDE: int
GL_TEXTURE_COORD_ARRAY_TYPE: int
GL_TEXTURE_CUBE_MAP: int
GL_TEXTURE_DEPTH: int
GL_TEXTURE_ENV: int
GL_TEXTURE_ENV_COLOR: int
GL_TEXTURE_ENV_MODE: int
GL_TEXTURE_FILTER_CONTROL: int
GL_TEXTURE_GEN_MODE: int
GL_TEXTURE_GEN_Q: int
GL_TEXTURE_GEN_R: int
GL_TEXTURE_GEN_S: int
GL_TEXTURE_GEN_T: int
GL_TEXTURE_GREEN_SIZE: int
GL_TEXTURE_HEIGHT: int
GL_TEXTURE_INTENSITY_SIZE: int
GL_TEXTURE_INTERNAL_FORMAT: int
GL_TEXTURE_LOD_BIAS: int
GL_TEXTURE_LUMINANCE_SIZE: int
GL_TEXTURE_MAG_FILTER: int
GL_TEXTURE_MATRIX: int
GL_TEXTURE_MAX_LEVEL: int
GL_TEXTURE_MAX_LOD: int
GL_TEXTURE_MIN_FILTER: int
GL_TEXTURE_MIN_LOD: int
GL_TEXTURE_PRIORITY: int
GL_TEXTURE_RED_SIZE: int
GL_TEXTURE_RESIDENT: int
GL_TEXTURE_STACK_DEPTH: int
GL_TEXTURE_WIDTH: int
GL_TEXTURE_WRAP_R: int
GL_TEXTURE_WRAP_S: int
GL_TEXTURE_WRAP_T: int
GL_TRANSFORM_BIT: int
GL_TRIANGLES: int
GL_TRIANGLE_FAN: int
GL_TRIANGLE_STRIP: int
GL_TRUE: int
GL_UNPACK_ALIGNMENT: int
GL_UNPACK_IMAGE_HEIGHT: int
GL_UNPACK_LSB_FIRST: int
GL_UNPACK_ROW_LENGTH: int
GL_UNPACK_SKIP_IMAGES: int
GL_UNPACK_SKIP_PIXELS: int
GL_UNPACK_SKIP_ROWS: int
GL_UNPACK_SWAP_BYTES: int
GL_UNSIGNED_BYTE: int
GL_UNSIGNED_BYTE_3_3_2: int
GL_UNSIGNED_INT: int
GL_UNSIGNED_INT_8_8_8_8: int
GL_UNSIGNED_INT_8_8_8_8_REV: int
GL_UNSIGNED_SHORT: int
GL_UNSIGNED_SHORT_4_4_4_4: int
GL_UNSIGNED_SHORT_5_5_5_1: int
GL_UNSIGNED_SHORT_5_6_5: int
GL_V2F: int
GL_V3F: int
GL_VENDOR: int
GL_VERSION: int
GL_VERTEX_ARRAY: int
GL_VERTEX_ARRAY_BUFFER_BINDING: int
GL_VERTEX_ARRAY_POINTER: int
GL_VERTEX_ARRAY_SIZE: int
GL_VERTEX_ARRAY_STRIDE: int
GL_VERTEX_ARRAY_TYPE: int
GL_VERTEX_PROGRAM_ARB: int
GL_VERTEX_PROGRAM_POINT_SIZE: int
GL_VIEWPORT: int
GL_VIEWPORT_BIT: int
GL_WRITE_ONLY: int
GL_XOR: int
GL_ZERO: int
GL_ZOOM_X: int
GL_ZOOM_Y: int
GLbitfield = ctypes.c_uint
GLboolean = ctypes.c_ubyte
GLbyte = ctypes.c_byte
GLchar = ctypes.c_char
GLclampd = ctypes.c_double
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLdouble_2: type[ctypes.Array[ctypes.c_double]]
GLdouble_3: type[ctypes.Array[ctypes.c_double]]
GLdouble_4: type[ctypes.Array[ctypes.c_double]]
GLenum = ctypes.c_uint
GLfixed = ctypes.c_int
GLfloat = ctypes.c_float
GLfloat_2: type[ctypes.Array[ctypes.c_float]]
GLfloat_3: type[ctypes.Array[ctypes.c_float]]
GLfloat_4: type[ctypes.Array[ctypes.c_float]]
GLhandle = ctypes.c_uint
GLint = ctypes.c_int
GLint64 = ctypes.c_long
GLintptr = ctypes.c_long
GLshort = ctypes.c_short
GLsizei = ctypes.c_int
GLsizeiptr = ctypes.c_long
GLubyte = ctypes.c_ubyte
GLubyte_3: type[ctypes.Array[ctypes.c_ubyte]]
GLuint = ctypes.c_uint
GLuint64 = ctypes.c_ulong
GLulong = ctypes.c_ulong
GLushort = ctypes.c_ushort
GLvoid: None
GLvoidp = ctypes.c_void_p

def as_8_bit(x: str | bytes, encoding: str = ...) -> bytes: ...
def buffer_offset(offset: int) -> ctypes.c_void_p: ...
def glAccum(op: int, value: float) -> None: ...
def glActiveStencilFaceEXT(face: int) -> None: ...
def glActiveTexture(texture: int) -> None: ...
def glAlphaFunc(func: int, ref: float) -> None: ...
def glAreTexturesResident(*args: float) -> bool: ...
def glArrayElement(i: int) -> None: ...
def glAttachShader(*args: Any, **kwargs: Any) -> NoReturn: ...
def glBegin(mode: int) -> None: ...
def glBeginQuery(*args: Any, **kwargs: Any) -> NoReturn: ...
def glBindBuffer(target: int, buffer: int) -> None: ...
def glBindTexture(target: int, texture: int) -> None: ...
def glBindVertexArray(*args: Any, **kwargs: Any) -> NoReturn: ...
def glBitmap(width: int, height: int, xorig: float, yorig: float, xmove: float, ymove: float, bitmap: _Array, unpacked: NDArray[Any] | None = ...) -> None: ...
def glBlendColor(red: float, green: float, blue: float, alpha: float) -> None: ...
def glBlendEquation(mode: int) -> None: ...
def glBlendEquationSeparate(modeRGB: int, modeAlpha: int) -> None: ...
def glBlendFunc(sfactor: int, dfactor: int) -> None: ...
def glBlendFuncSeparate(srcRGB: int, dstRGB: int, srcAlpha: int, dstAlpha: int) -> None: ...
def glBufferData(target: int, size: int | _Array | None, data: _Array | int | None = ..., usage: int | None = ...) -> None: ...
def glBufferSubData(target: int, offset: int, size: int | _Array, data: _Array | None = ...) -> None: ...
def glCallList(list: int) -> None: ...
def glCallLists(n: int, type: int, lists: _Array) -> None: ...
def glClear(mask: int) -> None: ...
def glClearAccum(red: float, green: float, blue: float, alpha: float) -> None: ...
def glClearColor(red: float, green: float, blue: float, alpha: float) -> None: ...
def glClearDepth(depth: float) -> None: ...
def glClearDepthf(depth: float) -> None: ...
def glClearIndex(*args: Any, **kwargs: Any) -> NoReturn: ...
def glClearStencil(s: int) -> None: ...
def glClientActiveTexture(texture: int) -> None: ...
def glClipPlane(plane: int, equation: _Array) -> None: ...
def glColor(*args: float) -> None: ...
def glColor3b(*a: int) -> None: ...
def glColor3bv(v: _Array) -> None: ...
def glColor3d(*a: float) -> None: ...
def glColor3dv(v: _Array) -> None: ...
def glColor3f(*a: float) -> None: ...
def glColor3fv(v: _Array) -> None: ...
def glColor3i(*a: int) -> None: ...
def glColor3iv(v: _Array) -> None: ...
def glColor3s(*a: int) -> None: ...
def glColor3sv(v: _Array) -> None: ...
def glColor3ub(*a: int) -> None: ...
def glColor3ubv(v: _Array) -> None: ...
def glColor3ui(*a: int) -> None: ...
def glColor3uiv(v: _Array) -> None: ...
def glColor3us(*a: int) -> None: ...
def glColor3usv(v: _Array) -> None: ...
def glColor4b(*a: int) -> None: ...
def glColor4bv(v: _Array) -> None: ...
def glColor4d(*a: float) -> None: ...
def glColor4dv(v: _Array) -> None: ...
def glColor4f(*a: float) -> None: ...
def glColor4fv(v: _Array) -> None: ...
def glColor4i(*a: int) -> None: ...
def glColor4iv(v: _Array) -> None: ...
def glColor4s(*a: int) -> None: ...
def glColor4sv(v: _Array) -> None: ...
def glColor4ub(*a: int) -> None: ...
def glColor4ubv(v: _Array) -> None: ...
def glColor4ui(*a: int) -> None: ...
def glColor4uiv(v: _Array) -> None: ...
def glColor4us(*a: int) -> None: ...
def glColor4usv(v: _Array) -> None: ...
def glColorMask(r: _Bool, g: _Bool, b: _Bool, a: _Bool) -> None: ...
def glColorMaterial(face: int, mode: int) -> None: ...
def glColorPointer(size: int, type: int, stride: int, pointer: _Pointer) -> None: ...
def glColorPointerb(array: _Array) -> None: ...
def glColorPointerd(array: _Array) -> None: ...
def glColorPointerf(p: _Array) -> None: ...
def glColorPointeri(array: _Array) -> None: ...
def glColorPointers(array: _Array) -> None: ...
def glColorPointerub(array: _Array) -> None: ...
def glColorPointerui(array: _Array) -> None: ...
def glColorPointerus(array: _Array) -> None: ...
def glCompileShader(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexImage1D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexImage2D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexImage3D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexSubImage1D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexSubImage2D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCompressedTexSubImage3D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCopyPixels(x: int, y: int, width: int, height: int, type: int) -> None: ...
def glCopyTexImage1D(target: int, level: int, internalformat: int, x: int, y: int, width: int, border: int) -> None: ...
def glCopyTexImage2D(target: int, level: int, internalformat: int, x: int, y: int, width: int, height: int, border: int) -> None: ...
def glCopyTexSubImage1D(target: int, level: int, xoffset: int, x: int, y: int, width: int) -> None: ...
def glCopyTexSubImage2D(target: int, level: int, xoffset: int, yoffset: int, x: int, y: int, width: int, height: int) -> None: ...
def glCopyTexSubImage3D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCreateProgram(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCreateShader(*args: Any, **kwargs: Any) -> NoReturn: ...
def glCullFace(mode: int) -> None: ...
def glDeleteBuffers(n: int, buffers: _Array) -> None: ...
def glDeleteLists(list: int, range: int) -> None: ...
def glDeleteQueries(*args: Any, **kwargs: Any) -> NoReturn: ...
def glDeleteTextures(textures: _Array, n: int | None = ...) -> None: ...
def glDepthFunc(func: int) -> None: ...
def glDepthMask(flag: _Bool) -> None: ...
def glDepthRange(near: float, far: float) -> None: ...
def glDisable(cap: int) -> None: ...
def glDisableClientState(array: int) -> None: ...
def glDrawArrays(mode: int, first: int, count: int) -> None: ...
def glDrawBuffer(mode: int) -> None: ...
def glDrawElements(mode: int, count: int, type: int, indices: _Pointer) -> None: ...
def glDrawPixels(width: int, height: int, format: int, type: int, pixels: _Array, unpacked: NDArray[Any] | None = ...) -> None: ...
def glDrawRangeElements(mode: int, start: int, end: int, count: int, type: int, indices: _Pointer) -> None: ...
def glEdgeFlag(flag: _Bool) -> None: ...
def glEdgeFlagPointer(*args: Any, **kwargs: Any) -> NoReturn: ...
def glEdgeFlagv(flag: _Array) -> None: ...
def glEnable(cap: int) -> None: ...
def glEnableClientState(array: int) -> None: ...
def glEnableVertexAttribArray(*args: Any, **kwargs: Any) -> NoReturn: ...
def glEnd() -> None: ...
def glEndList() -> None: ...
def glEndQuery(*args: Any, **kwargs: Any) -> NoReturn: ...
def glEvalCoord1d(u: float) -> None: ...
def glEvalCoord1dv(u: _Array) -> None: ...
def glEvalCoord1f(u: float) -> None: ...
def glEvalCoord1fv(u: _Array) -> None: ...
def glEvalCoord2d(u: float, v: float) -> None: ...
def glEvalCoord2dv(uv: _Array) -> None: ...
def glEvalCoord2f(u: float, v: float) -> None: ...
def glEvalCoord2fv(uv: _Array) -> None: ...
def glEvalMesh1(mode: int, i1: int, i2: int) -> None: ...
def glEvalMesh2(mode: int, i1: int, i2: int, j1: int, j2: int) -> None: ...
def glEvalPoint1(i: int) -> None: ...
def glEvalPoint2(i: int, j: int) -> None: ...
def glFeedbackBuffer(size: int, type: int, buffer: _Array | None = ...) -> Any: ...
def glFinish() -> None: ...
def glFlush() -> None: ...
def glFogCoordPointer(type: int, stride: int, pointer: _Array) -> None: ...
def glFogCoordPointerEXT(type: int, stride: int, pointer: _Array) -> None: ...
def glFogCoordd(*a: float) -> None: ...
def glFogCoorddEXT(*a: float) -> None: ...
def glFogCoorddv(*a: _Array) -> None: ...
def glFogCoorddvEXT(*a: float) -> None: ...
def glFogCoordf(*a: float) -> None: ...
def glFogCoordfEXT(*a: float) -> None: ...
def glFogCoordfv(*a: _Array) -> None: ...
def glFogCoordfvEXT(*a: float) -> None: ...
def glFogf(pname: int, param: float) -> None: ...
def glFogfv(pname: int, params: _Array) -> None: ...
def glFogi(pname: int, param: int) -> None: ...
def glFogiv(pname: int, params: _Array) -> None: ...
def glFrontFace(mode: int) -> None: ...
def glFrustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> None: ...
def glGenBuffers(n: int) -> int | NDArray[np.uint32]: ...
def glGenLists(range: int) -> int: ...
def glGenQueries(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGenTextures(n: int) -> np.uint32 | NDArray[np.uint32]: ...
def glGenVertexArrays(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGenerateMipmap(target: int) -> None: ...
def glGetBoolean(pname: int) -> _Got: ...
def glGetBooleanv(pname: int) -> _Got: ...
def glGetBufferParameteriv(target: int, pname: int) -> int: ...
def glGetBufferPointerv(target: int, pname: int) -> int | None: ...
def glGetBufferSubData(target: int, offset: int, size: int, data: _Array | None = ...) -> NDArray[np.uint8]: ...
def glGetClipPlane(plane: int) -> NDArray[np.float64]: ...
def glGetCompressedTexImage(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGetDouble(pname: int) -> _Got: ...
def glGetDoublev(pname: int) -> _Got: ...
def glGetError() -> int: ...
def glGetFloat(pname: int) -> _Got: ...
def glGetFloatv(pname: int) -> _Got: ...
def glGetInteger(pname: int) -> _Got: ...
def glGetIntegerv(pname: int) -> _Got: ...
def glGetLightfv(light: int, pname: int) -> _Got: ...
def glGetLightiv(light: int, pname: int) -> _Got: ...
def glGetMapdv(target: int, query: int, v: _Array | None = ...) -> _Got: ...
def glGetMapfv(target: int, query: int, v: _Array | None = ...) -> _Got: ...
def glGetMapiv(target: int, query: int, v: _Array | None = ...) -> _Got: ...
def glGetMaterialfv(face: int, pname: int) -> _Got: ...
def glGetMaterialiv(face: int, pname: int) -> _Got: ...
def glGetPixelMapfv(map: _Array, values: _Array | None = ...) -> NDArray[Any]: ...
def glGetPixelMapuiv(map: _Array, values: _Array | None = ...) -> NDArray[Any]: ...
def glGetPixelMapusv(map: _Array, values: _Array | None = ...) -> NDArray[Any]: ...
def glGetPointerv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGetPolygonStipple() -> NDArray[np.uint8]: ...
def glGetQueryObjectiv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGetQueryObjectuiv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGetQueryiv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glGetString(name: int) -> bytes | None: ...
def glGetTexEnvfv(target: int, pname: int) -> _Got: ...
def glGetTexEnviv(target: int, pname: int) -> _Got: ...
def glGetTexGendv(coord: int, pname: int) -> _Got: ...
def glGetTexGenfv(coord: int, pname: int) -> _Got: ...
def glGetTexGeniv(coord: int, pname: int) -> _Got: ...
def glGetTexImage(target: int, level: int, format: int, type: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glGetTexLevelParameterfv(target: int, level: int, pname: int) -> _Got: ...
def glGetTexLevelParameteriv(target: int, level: int, pname: int) -> _Got: ...
def glGetTexParameterfv(target: int, pname: int) -> _Got: ...
def glGetTexParameteriv(target: int, pname: int) -> _Got: ...
def glGetUniformLocation(*args: Any, **kwargs: Any) -> NoReturn: ...
def glHint(target: int, mode: int) -> None: ...
def glIndexMask(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexPointer(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexd(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexdv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexf(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexfv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexi(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexiv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexs(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexsv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexub(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIndexubv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glInitNames() -> None: ...
def glInterleavedArrays(format: int, stride: int, pointer: _Pointer) -> None: ...
def glIsBuffer(buffer: int) -> bool: ...
def glIsEnabled(cap: int) -> bool: ...
def glIsList(list: int) -> bool: ...
def glIsQuery(*args: Any, **kwargs: Any) -> NoReturn: ...
def glIsTexture(texture: int) -> bool: ...
def glLight(light: int, pname: int, params: _Array) -> None: ...
def glLightModelf(pname: int, param: float) -> None: ...
def glLightModelfv(pname: int, params: _Array) -> None: ...
def glLightModeli(pname: int, param: int) -> None: ...
def glLightModeliv(pname: int, params: _Array) -> None: ...
def glLightf(light: int, pname: int, param: float) -> None: ...
def glLightfv(light: int, pname: int, params: _Array) -> None: ...
def glLighti(light: int, pname: int, param: int) -> None: ...
def glLightiv(light: int, pname: int, params: _Array) -> None: ...
def glLineStipple(factor: int, pattern: int) -> None: ...
def glLineWidth(width: float) -> None: ...
def glLinkProgram(*args: Any, **kwargs: Any) -> NoReturn: ...
def glListBase(base: int) -> None: ...
def glLoadIdentity() -> None: ...
def glLoadMatrixd(m: _Array) -> None: ...
def glLoadMatrixf(m: _Array) -> None: ...
def glLoadName(name: int) -> None: ...
def glLoadTransposeMatrixd(m: _Array) -> None: ...
def glLoadTransposeMatrixf(m: _Array) -> None: ...
def glLogicOp(opcode: int) -> None: ...
def glMap1d(target: int, u1: float, u2: float, *rest: _Array) -> None: ...
def glMap1f(target: int, u1: float, u2: float, *rest: _Array) -> None: ...
def glMap2d(target: int, u1: float, u2: float, *rest: _Array) -> None: ...
def glMap2f(target: int, u1: float, u2: float, *rest: _Array) -> None: ...
def glMapBuffer(target: int, access: int) -> int: ...
def glMapGrid1d(un: int, u1: float, u2: float) -> None: ...
def glMapGrid1f(un: int, u1: float, u2: float) -> None: ...
def glMapGrid2d(un: int, u1: float, u2: float, vn: int, v1: float, v2: float) -> None: ...
def glMapGrid2f(un: int, u1: float, u2: float, vn: int, v1: float, v2: float) -> None: ...
def glMaterial(face: int, pname: int, *args: float) -> None: ...
def glMaterialf(face: int, pname: int, param: float) -> None: ...
def glMaterialfv(face: int, pname: int, params: _Array) -> None: ...
def glMateriali(face: int, pname: int, param: int) -> None: ...
def glMaterialiv(face: int, pname: int, params: _Array) -> None: ...
def glMatrixMode(mode: int) -> None: ...
def glMultMatrixd(m: _Array) -> None: ...
def glMultMatrixf(m: _Array) -> None: ...
def glMultTransposeMatrixd(m: _Array) -> None: ...
def glMultTransposeMatrixf(m: _Array) -> None: ...
def glMultiDrawArrays(mode: int, first: int, count: int, drawcount: int) -> None: ...
def glMultiDrawElements(mode: int, count: int, type: int, indices: _Array, drawcount: int) -> None: ...
def glMultiTexCoord1d(target: int, *a: float) -> None: ...
def glMultiTexCoord1dv(target: int, v: _Array) -> None: ...
def glMultiTexCoord1f(target: int, *a: float) -> None: ...
def glMultiTexCoord1fv(target: int, v: _Array) -> None: ...
def glMultiTexCoord1i(target: int, *a: int) -> None: ...
def glMultiTexCoord1iv(target: int, v: _Array) -> None: ...
def glMultiTexCoord1s(target: int, *a: int) -> None: ...
def glMultiTexCoord1sv(target: int, v: _Array) -> None: ...
def glMultiTexCoord2d(target: int, *a: float) -> None: ...
def glMultiTexCoord2dv(target: int, v: _Array) -> None: ...
def glMultiTexCoord2f(target: int, *a: float) -> None: ...
def glMultiTexCoord2fv(target: int, v: _Array) -> None: ...
def glMultiTexCoord2i(target: int, *a: int) -> None: ...
def glMultiTexCoord2iv(target: int, v: _Array) -> None: ...
def glMultiTexCoord2s(target: int, *a: int) -> None: ...
def glMultiTexCoord2sv(target: int, v: _Array) -> None: ...
def glMultiTexCoord3d(target: int, *a: float) -> None: ...
def glMultiTexCoord3dv(target: int, v: _Array) -> None: ...
def glMultiTexCoord3f(target: int, *a: float) -> None: ...
def glMultiTexCoord3fv(target: int, v: _Array) -> None: ...
def glMultiTexCoord3i(target: int, *a: int) -> None: ...
def glMultiTexCoord3iv(target: int, v: _Array) -> None: ...
def glMultiTexCoord3s(target: int, *a: int) -> None: ...
def glMultiTexCoord3sv(target: int, v: _Array) -> None: ...
def glMultiTexCoord4d(target: int, *a: float) -> None: ...
def glMultiTexCoord4dv(target: int, v: _Array) -> None: ...
def glMultiTexCoord4f(target: int, *a: float) -> None: ...
def glMultiTexCoord4fv(target: int, v: _Array) -> None: ...
def glMultiTexCoord4i(target: int, *a: int) -> None: ...
def glMultiTexCoord4iv(target: int, v: _Array) -> None: ...
def glMultiTexCoord4s(target: int, *a: int) -> None: ...
def glMultiTexCoord4sv(target: int, v: _Array) -> None: ...
def glNewList(list: int, mode: int) -> None: ...
def glNormal(x: float, y: float, z: float) -> None: ...
def glNormal3b(x: int, y: int, z: int) -> None: ...
def glNormal3bv(v: _Array) -> None: ...
def glNormal3d(x: float, y: float, z: float) -> None: ...
def glNormal3dv(v: _Array) -> None: ...
def glNormal3f(x: float, y: float, z: float) -> None: ...
def glNormal3fv(v: _Array) -> None: ...
def glNormal3i(x: int, y: int, z: int) -> None: ...
def glNormal3iv(v: _Array) -> None: ...
def glNormal3s(x: int, y: int, z: int) -> None: ...
def glNormal3sv(v: _Array) -> None: ...
def glNormalPointer(type: int, stride: int, pointer: _Pointer) -> None: ...
def glNormalPointerb(array: _Array) -> None: ...
def glNormalPointerd(array: _Array) -> None: ...
def glNormalPointerf(p: _Array) -> None: ...
def glNormalPointeri(array: _Array) -> None: ...
def glNormalPointers(array: _Array) -> None: ...
def glOrtho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> None: ...
def glPassThrough(token: int) -> None: ...
def glPixelMapfv(map: _Array, mapsize: _Array, values: _Array | None = ...) -> None: ...
def glPixelMapuiv(map: _Array, mapsize: _Array, values: _Array | None = ...) -> None: ...
def glPixelMapusv(map: _Array, mapsize: _Array, values: _Array | None = ...) -> None: ...
def glPixelStoref(pname: int, param: float) -> None: ...
def glPixelStorei(pname: int, param: int) -> None: ...
def glPixelTransferf(pname: int, param: float) -> None: ...
def glPixelTransferi(pname: int, param: int) -> None: ...
def glPixelZoom(xfactor: float, yfactor: float) -> None: ...
def glPointParameterf(*args: Any, **kwargs: Any) -> NoReturn: ...
def glPointParameterfv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glPointParameteri(*args: Any, **kwargs: Any) -> NoReturn: ...
def glPointParameteriv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glPointSize(size: float) -> None: ...
def glPolygonMode(face: int, mode: int) -> None: ...
def glPolygonOffset(factor: float, units: float) -> None: ...
def glPolygonStipple(mask: _Array, unpacked: NDArray[Any] | None = ...) -> None: ...
def glPopAttrib() -> None: ...
def glPopClientAttrib() -> None: ...
def glPopMatrix() -> None: ...
def glPopName() -> None: ...
def glPrioritizeTextures(*args: float) -> None: ...
def glPushAttrib(mask: int) -> None: ...
def glPushClientAttrib(mask: int) -> None: ...
def glPushMatrix() -> None: ...
def glPushName(name: int) -> None: ...
def glRasterPos(*args: float) -> None: ...
def glRasterPos2d(*a: float) -> None: ...
def glRasterPos2dv(v: _Array) -> None: ...
def glRasterPos2f(*a: float) -> None: ...
def glRasterPos2fv(v: _Array) -> None: ...
def glRasterPos2i(*a: int) -> None: ...
def glRasterPos2iv(v: _Array) -> None: ...
def glRasterPos2s(*a: int) -> None: ...
def glRasterPos2sv(v: _Array) -> None: ...
def glRasterPos3d(*a: float) -> None: ...
def glRasterPos3dv(v: _Array) -> None: ...
def glRasterPos3f(*a: float) -> None: ...
def glRasterPos3fv(v: _Array) -> None: ...
def glRasterPos3i(*a: int) -> None: ...
def glRasterPos3iv(v: _Array) -> None: ...
def glRasterPos3s(*a: int) -> None: ...
def glRasterPos3sv(v: _Array) -> None: ...
def glRasterPos4d(x: float, y: float, z: float, w: float) -> None: ...
def glRasterPos4dv(v: _Array) -> None: ...
def glRasterPos4f(*a: float) -> None: ...
def glRasterPos4fv(v: _Array) -> None: ...
def glRasterPos4i(*a: int) -> None: ...
def glRasterPos4iv(v: _Array) -> None: ...
def glRasterPos4s(*a: int) -> None: ...
def glRasterPos4sv(v: _Array) -> None: ...
def glReadBuffer(mode: int) -> None: ...
def glReadPixels(x: int, y: int, width: int, height: int, format: int, type: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsb(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsd(x: float, y: float, width: float, height: float, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsf(x: float, y: float, width: float, height: float, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsi(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelss(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsub(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsui(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glReadPixelsus(x: int, y: int, width: int, height: int, format: int, array: _Array | None = ..., outputType: type | None = ...) -> NDArray[Any] | bytes: ...
def glRectd(x1: float, y1: float, x2: float, y2: float) -> None: ...
def glRectdv(v1: _Array, v2: _Array) -> None: ...
def glRectf(x1: float, y1: float, x2: float, y2: float) -> None: ...
def glRectfv(v1: _Array, v2: _Array) -> None: ...
def glRecti(x1: int, y1: int, x2: int, y2: int) -> None: ...
def glRectiv(v1: _Array, v2: _Array) -> None: ...
def glRects(x1: int, y1: int, x2: int, y2: int) -> None: ...
def glRectsv(v1: _Array, v2: _Array) -> None: ...
def glRenderMode(mode: int) -> int | list[GLSelectRecord] | list[Any]: ...
def glRotate(angle: float, x: float, y: float, z: float) -> None: ...
def glRotated(angle: float, x: float, y: float, z: float) -> None: ...
def glRotatef(angle: float, x: float, y: float, z: float) -> None: ...
def glSampleCoverage(value: int, invert: _Bool) -> None: ...
def glScale(x: float, y: float, z: float) -> None: ...
def glScaled(x: float, y: float, z: float) -> None: ...
def glScalef(x: float, y: float, z: float) -> None: ...
def glScissor(x: int, y: int, width: int, height: int) -> None: ...
def glSecondaryColor3b(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3bv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3d(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3dv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3f(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3fv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3i(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3iv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3s(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3sv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3ub(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3ubv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3ui(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3uiv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3us(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColor3usv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSecondaryColorPointer(*args: Any, **kwargs: Any) -> NoReturn: ...
def glSelectBuffer(size: int, buffer: _Array | None = ...) -> Any: ...
def glShadeModel(mode: int) -> None: ...
def glShaderSource(*args: Any, **kwargs: Any) -> NoReturn: ...
def glStencilFunc(func: int, ref: int, mask: int) -> None: ...
def glStencilFuncSeparate(face: int, func: int, ref: float, mask: int) -> None: ...
def glStencilMask(mask: int) -> None: ...
def glStencilMaskSeparate(face: int, mask: int) -> None: ...
def glStencilOp(sfail: int, dpfail: int, dppass: int) -> None: ...
def glStencilOpSeparate(face: int, sfail: int, dpfail: int, dppass: int) -> None: ...
def glTexCoord(*a: float) -> None: ...
def glTexCoord1d(*a: float) -> None: ...
def glTexCoord1dv(v: _Array) -> None: ...
def glTexCoord1f(*a: float) -> None: ...
def glTexCoord1fv(v: _Array) -> None: ...
def glTexCoord1i(*a: int) -> None: ...
def glTexCoord1iv(v: _Array) -> None: ...
def glTexCoord1s(*a: int) -> None: ...
def glTexCoord1sv(v: _Array) -> None: ...
def glTexCoord2d(*a: float) -> None: ...
def glTexCoord2dv(v: _Array) -> None: ...
def glTexCoord2f(*a: float) -> None: ...
def glTexCoord2fv(v: _Array) -> None: ...
def glTexCoord2i(*a: int) -> None: ...
def glTexCoord2iv(v: _Array) -> None: ...
def glTexCoord2s(*a: int) -> None: ...
def glTexCoord2sv(v: _Array) -> None: ...
def glTexCoord3d(*a: float) -> None: ...
def glTexCoord3dv(v: _Array) -> None: ...
def glTexCoord3f(*a: float) -> None: ...
def glTexCoord3fv(v: _Array) -> None: ...
def glTexCoord3i(*a: int) -> None: ...
def glTexCoord3iv(v: _Array) -> None: ...
def glTexCoord3s(*a: int) -> None: ...
def glTexCoord3sv(v: _Array) -> None: ...
def glTexCoord4d(*a: float) -> None: ...
def glTexCoord4dv(v: _Array) -> None: ...
def glTexCoord4f(*a: float) -> None: ...
def glTexCoord4fv(v: _Array) -> None: ...
def glTexCoord4i(*a: int) -> None: ...
def glTexCoord4iv(v: _Array) -> None: ...
def glTexCoord4s(*a: int) -> None: ...
def glTexCoord4sv(v: _Array) -> None: ...
def glTexCoordPointer(size: int, type: int, stride: int, pointer: _Pointer) -> None: ...
def glTexCoordPointerf(p: _Array) -> None: ...
def glTexEnvf(target: int, pname: int, param: float) -> None: ...
def glTexEnvfv(target: int, pname: int, params: _Array) -> None: ...
def glTexEnvi(target: int, pname: int, param: int) -> None: ...
def glTexEnviv(target: int, pname: int, params: _Array) -> None: ...
def glTexGend(coord: int, pname: int, param: float) -> None: ...
def glTexGendv(coord: int, pname: int, params: _Array) -> None: ...
def glTexGenf(coord: int, pname: int, param: float) -> None: ...
def glTexGenfv(coord: int, pname: int, params: _Array) -> None: ...
def glTexGeni(coord: int, pname: int, param: int) -> None: ...
def glTexGeniv(coord: int, pname: int, params: _Array) -> None: ...
def glTexImage1D(target: int, level: int, internalformat: int, width: int, border: int, format: int, type: int, pixels: _Array) -> None: ...
def glTexImage2D(target: int, level: int, internalformat: int, width: int, height: int, border: int, format: int, type: int, pixels: _Array) -> None: ...
def glTexImage3D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glTexParameterf(target: int, pname: int, param: float) -> None: ...
def glTexParameterfv(target: int, pname: int, params: _Array) -> None: ...
def glTexParameteri(target: int, pname: int, param: int) -> None: ...
def glTexParameteriv(target: int, pname: int, params: _Array) -> None: ...
def glTexSubImage1D(target: int, level: int, xoffset: int, width: int, format: int, type: int, pixels: _Array) -> None: ...
def glTexSubImage2D(target: int, level: int, xoffset: int, yoffset: int, width: int, height: int, format: int, type: int, pixels: _Array) -> None: ...
def glTexSubImage3D(*args: Any, **kwargs: Any) -> NoReturn: ...
def glTranslate(x: float, y: float, z: float) -> None: ...
def glTranslated(x: float, y: float, z: float) -> None: ...
def glTranslatef(x: float, y: float, z: float) -> None: ...
def glUniform1f(*args: Any, **kwargs: Any) -> NoReturn: ...
def glUniform3f(*args: Any, **kwargs: Any) -> NoReturn: ...
def glUniform4f(*args: Any, **kwargs: Any) -> NoReturn: ...
def glUniformMatrix4fv(*args: Any, **kwargs: Any) -> NoReturn: ...
def glUnmapBuffer(target: int) -> bool: ...
def glUseProgram(*args: Any, **kwargs: Any) -> NoReturn: ...
def glVertex(*args: float) -> None: ...
def glVertex2d(*a: float) -> None: ...
def glVertex2dv(v: _Array) -> None: ...
def glVertex2f(*a: float) -> None: ...
def glVertex2fv(v: _Array) -> None: ...
def glVertex2i(*a: int) -> None: ...
def glVertex2iv(v: _Array) -> None: ...
def glVertex2s(*a: int) -> None: ...
def glVertex2sv(v: _Array) -> None: ...
def glVertex3d(*a: float) -> None: ...
def glVertex3dv(v: _Array) -> None: ...
def glVertex3f(*a: float) -> None: ...
def glVertex3fv(v: _Array) -> None: ...
def glVertex3i(*a: int) -> None: ...
def glVertex3iv(v: _Array) -> None: ...
def glVertex3s(*a: int) -> None: ...
def glVertex3sv(v: _Array) -> None: ...
def glVertex4d(*a: float) -> None: ...
def glVertex4dv(v: _Array) -> None: ...
def glVertex4f(*a: float) -> None: ...
def glVertex4fv(v: _Array) -> None: ...
def glVertex4i(*a: int) -> None: ...
def glVertex4iv(v: _Array) -> None: ...
def glVertex4s(*a: int) -> None: ...
def glVertex4sv(v: _Array) -> None: ...
def glVertexAttribPointer(*args: Any, **kwargs: Any) -> NoReturn: ...
def glVertexPointer(size: int, type: int, stride: int, pointer: _Pointer) -> None: ...
def glVertexPointerd(array: _Array) -> None: ...
def glVertexPointerf(p: _Array) -> None: ...
def glVertexPointeri(array: _Array) -> None: ...
def glVertexPointers(array: _Array) -> None: ...
def glViewport(x: int, y: int, width: int, height: int) -> None: ...
def glWindowPos2d(*a: float) -> None: ...
def glWindowPos2dv(v: _Array) -> None: ...
def glWindowPos2f(*a: float) -> None: ...
def glWindowPos2fv(v: _Array) -> None: ...
def glWindowPos2i(*a: int) -> None: ...
def glWindowPos2iv(v: _Array) -> None: ...
def glWindowPos2s(*a: int) -> None: ...
def glWindowPos2sv(v: _Array) -> None: ...
def glWindowPos3d(x: float, y: float, z: float) -> None: ...
def glWindowPos3dv(v: _Array) -> None: ...
def glWindowPos3f(*a: float) -> None: ...
def glWindowPos3fv(v: _Array) -> None: ...
def glWindowPos3i(*a: int) -> None: ...
def glWindowPos3iv(v: _Array) -> None: ...
def glWindowPos3s(*a: int) -> None: ...
def glWindowPos3sv(v: _Array) -> None: ...
def gluBeginCurve(nurb: GLUnurbs) -> None: ...
def gluBeginPolygon(tess: GLUtesselator) -> None: ...
def gluBeginSurface(nurb: GLUnurbs) -> None: ...
def gluBeginTrim(nurb: GLUnurbs) -> None: ...
def gluBuild1DMipmaps(target: int, internalFormat: int, width: int, format: int, type: int, data: _Array) -> int: ...
def gluBuild2DMipmaps(target: int, internalFormat: int, width: int, height: int, format: int, type: int, data: _Array) -> int: ...
def gluCylinder(quad: GLUquadric, base: float, top: float, height: float, slices: int, stacks: int) -> None: ...
def gluDeleteNurbsRenderer(nurb: GLUnurbs) -> None: ...
def gluDeleteQuadric(quad: GLUquadric) -> None: ...
def gluDeleteTess(tess: GLUtesselator) -> None: ...
def gluDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int) -> None: ...
def gluEndCurve(nurb: GLUnurbs) -> None: ...
def gluEndPolygon(tess: GLUtesselator) -> None: ...
def gluEndSurface(nurb: GLUnurbs) -> None: ...
def gluEndTrim(nurb: GLUnurbs) -> None: ...
def gluErrorString(errorCode: int) -> bytes | None: ...
def gluGetNurbsProperty(nurb: GLUnurbs, property: int) -> float: ...
def gluGetTessProperty(tess: GLUtesselator, which: int) -> float: ...
def gluLoadSamplingMatrices(nurb: GLUnurbs, model: _Array | None, perspective: _Array, view: _Array | None) -> None: ...
def gluLookAt(eyeX: float, eyeY: float, eyeZ: float, centerX: float, centerY: float, centerZ: float, upX: float, upY: float, upZ: float) -> None: ...
def gluNewNurbsRenderer() -> GLUnurbs: ...
def gluNewQuadric() -> GLUquadric: ...
def gluNewTess() -> GLUtesselator: ...
def gluNextContour(tess: GLUtesselator, type: int) -> None: ...
def gluNurbsCallback(nurb: GLUnurbs, which: int, fn: Callable[..., Any] | None) -> None: ...
def gluNurbsCallbackData(nurb: GLUnurbs, data: _Array) -> None: ...
def gluNurbsCurve(nurb: GLUnurbs, knots: _Array, control: _Array, type: int) -> None: ...
def gluNurbsProperty(nurb: GLUnurbs, property: int, value: float) -> None: ...
def gluNurbsSurface(nurb: GLUnurbs, sKnots: _Array, tKnots: _Array, control: _Array, type: int) -> None: ...
def gluOrtho2D(left: float, right: float, bottom: float, top: float) -> None: ...
def gluPartialDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int, start: float, sweep: float) -> None: ...
def gluPerspective(fovy: float, aspect: float, zNear: float, zFar: float) -> None: ...
def gluPickMatrix(x: float, y: float, delx: float, dely: float, viewport: _Array) -> None: ...
def gluProject(objX: float, objY: float, objZ: float, model: _Array | None = ..., proj: _Array | None = ..., view: _Array | None = ...) -> tuple[float, float, float]: ...
def gluPwlCurve(nurb: GLUnurbs, data: _Array, type: int) -> None: ...
def gluQuadricCallback(quad: GLUquadric, which: int, callback: Callable[..., Any] | None) -> None: ...
def gluQuadricDrawStyle(quad: GLUquadric, draw: int) -> None: ...
def gluQuadricNormals(quad: GLUquadric, normal: int) -> None: ...
def gluQuadricOrientation(quad: GLUquadric, orientation: int) -> None: ...
def gluQuadricTexture(quad: GLUquadric, texture: int) -> None: ...
def gluScaleImage(format: int, widthin: int, heightin: int, typein: int, datain: _Array, widthout: int, heightout: int, typeout: int, dataout: _Array) -> int: ...
def gluSphere(quad: GLUquadric, radius: float, slices: int, stacks: int) -> None: ...
def gluTessBeginContour(tess: GLUtesselator) -> None: ...
def gluTessBeginPolygon(tess: GLUtesselator, data: Any | None = ...) -> None: ...
def gluTessCallback(tess: GLUtesselator, which: int, fn: Callable[..., Any] | None) -> None: ...
def gluTessEndContour(tess: GLUtesselator) -> None: ...
def gluTessEndPolygon(tess: GLUtesselator) -> None: ...
def gluTessNormal(tess: GLUtesselator, x: float, y: float, z: float) -> None: ...
def gluTessProperty(tess: GLUtesselator, which: int, value: float) -> None: ...
def gluTessVertex(tess: GLUtesselator, location: _Array, data: Any) -> None: ...
def gluUnProject(winX: float, winY: float, winZ: float, model: _Array | None = ..., proj: _Array | None = ..., view: _Array | None = ...) -> tuple[float, ...]: ...
def gluUnProject4(winX: float, winY: float, winZ: float, clipW: float, model: _Array | None = ..., proj: _Array | None = ..., view: _Array | None = ..., near: float = ..., far: float = ...) -> tuple[float, ...]: ...
def glutAddMenuEntry(label: str | bytes, value: int) -> None: ...
def glutAddSubMenu(label: str | bytes, submenu: int) -> None: ...
def glutAppStatusFunc(func: Callable[..., Any] | None) -> None: ...
def glutAttachMenu(button: int) -> None: ...
def glutBitmapCharacter(font: int, character: int) -> None: ...
def glutBitmapHeight(font: int) -> int: ...
def glutBitmapLength(font: int, string: str | bytes) -> int: ...
def glutBitmapString(font: int, string: str | bytes) -> None: ...
def glutBitmapWidth(font: int, character: int) -> int: ...
def glutButtonBoxFunc(func: Callable[..., Any] | None) -> None: ...
def glutChangeToMenuEntry(item: int, label: str | bytes, value: int) -> None: ...
def glutChangeToSubMenu(item: int, label: str | bytes, submenu: int) -> None: ...
def glutCheckLoop() -> None: ...
def glutCloseFunc(func: Callable[..., Any] | None) -> None: ...
def glutCopyColormap(wid: int) -> None: ...
def glutCreateMenu(func: Callable[..., Any] | None) -> int: ...
def glutCreateSubWindow(parent: int, x: int, y: int, width: int, height: int) -> int: ...
def glutCreateWindow(title: str | bytes = ...) -> int: ...
def glutDestroyMenu(mid: int) -> None: ...
def glutDestroyWindow(wid: int) -> None: ...
def glutDetachMenu(button: int) -> None: ...
def glutDeviceGet(what: int) -> int: ...
def glutDialsFunc(func: Callable[..., Any] | None) -> None: ...
def glutDisplayFunc(func: Callable[..., Any] | None) -> None: ...
def glutEntryFunc(func: Callable[..., Any] | None) -> None: ...
def glutEstablishOverlay() -> None: ...
def glutExit() -> None: ...
def glutExtensionSupported(name: str | bytes) -> int: ...
def glutForceJoystickFunc() -> None: ...
def glutFullScreen() -> None: ...
def glutFullScreenToggle() -> None: ...
def glutGet(what: int) -> int: ...
def glutGetColor(index: int, component: int) -> float: ...
def glutGetMenu() -> int: ...
def glutGetModifiers() -> int: ...
def glutGetProcAddress(name: str | bytes) -> None: ...
def glutGetWindow() -> int: ...
def glutHideOverlay() -> None: ...
def glutHideWindow() -> None: ...
def glutIconifyWindow() -> None: ...
def glutIdleFunc(func: Callable[..., Any] | None) -> None: ...
def glutIgnoreKeyRepeat(ignore: int) -> None: ...
def glutInit(*argv: str | bytes) -> list[str]: ...
def glutInitContextFlags(flags: int) -> None: ...
def glutInitContextFunc(func: Callable[..., Any] | None) -> None: ...
def glutInitContextProfile(profile: int) -> None: ...
def glutInitContextVersion(major: int, minor: int) -> None: ...
def glutInitDisplayMode(mode: int) -> None: ...
def glutInitDisplayString(string: str | bytes) -> None: ...
def glutInitWindowPosition(x: int, y: int) -> None: ...
def glutInitWindowSize(width: int, height: int) -> None: ...
def glutJoystickFunc(func: Callable[..., Any] | None) -> None: ...
def glutKeyboardFunc(func: Callable[..., Any] | None) -> None: ...
def glutKeyboardUpFunc(func: Callable[..., Any] | None) -> None: ...
def glutLayerGet(what: int) -> int: ...
def glutLeaveFullScreen() -> None: ...
def glutLeaveMainLoop() -> None: ...
def glutMainLoop() -> None: ...
def glutMainLoopEvent() -> None: ...
def glutMenuStateFunc(func: Callable[..., Any] | None) -> None: ...
def glutMenuStatusFunc(func: Callable[..., Any] | None) -> None: ...
def glutMotionFunc(func: Callable[..., Any] | None) -> None: ...
def glutMouseFunc(func: Callable[..., Any] | None) -> None: ...
def glutMouseWheelFunc(func: Callable[..., Any] | None) -> None: ...
def glutMultiButtonFunc(func: Callable[..., Any] | None) -> None: ...
def glutMultiEntryFunc(func: Callable[..., Any] | None) -> None: ...
def glutMultiMotionFunc(func: Callable[..., Any] | None) -> None: ...
def glutMultiPassiveFunc(func: Callable[..., Any] | None) -> None: ...
def glutOverlayDisplayFunc(func: Callable[..., Any] | None) -> None: ...
def glutPassiveMotionFunc(func: Callable[..., Any] | None) -> None: ...
def glutPopWindow() -> None: ...
def glutPositionFunc(func: Callable[..., Any] | None) -> None: ...
def glutPositionWindow(x: int, y: int) -> None: ...
def glutPostOverlayRedisplay() -> None: ...
def glutPostRedisplay() -> None: ...
def glutPostWindowRedisplay(wid: int) -> None: ...
def glutPushWindow() -> None: ...
def glutRemoveMenuItem(item: int) -> None: ...
def glutRemoveOverlay() -> None: ...
def glutReportErrors() -> None: ...
def glutReshapeFunc(func: Callable[..., Any] | None) -> None: ...
def glutReshapeWindow(width: int, height: int) -> None: ...
def glutSetColor(index: int, r: float, g: float, b: float) -> None: ...
def glutSetCursor(cursor: int) -> None: ...
def glutSetIconTitle(title: str | bytes) -> None: ...
def glutSetKeyRepeat(mode: int) -> None: ...
def glutSetMenu(mid: int) -> None: ...
def glutSetMenuFont(mid: int, font: int) -> None: ...
def glutSetOption(what: int, value: int) -> None: ...
def glutSetWindow(wid: int) -> None: ...
def glutSetWindowTitle(title: str | bytes) -> None: ...
def glutShowOverlay() -> None: ...
def glutShowWindow() -> None: ...
def glutSolidCone(base: float, height: float, slices: int, stacks: int) -> None: ...
def glutSolidCube(size: float) -> None: ...
def glutSolidCylinder(radius: float, height: float, slices: int, stacks: int) -> None: ...
def glutSolidDodecahedron() -> None: ...
def glutSolidIcosahedron() -> None: ...
def glutSolidOctahedron() -> None: ...
def glutSolidRhombicDodecahedron() -> None: ...
def glutSolidSierpinskiSponge(num_levels: int, offset: _Array, scale: float) -> None: ...
def glutSolidSphere(radius: float, slices: int, stacks: int) -> None: ...
def glutSolidTeacup(*args: Any, **kwargs: Any) -> NoReturn: ...
def glutSolidTeapot(size: float) -> None: ...
def glutSolidTeaspoon(*args: Any, **kwargs: Any) -> NoReturn: ...
def glutSolidTetrahedron() -> None: ...
def glutSolidTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None: ...
def glutSpaceballButtonFunc(func: Callable[..., Any] | None) -> None: ...
def glutSpaceballMotionFunc(func: Callable[..., Any] | None) -> None: ...
def glutSpaceballRotateFunc(func: Callable[..., Any] | None) -> None: ...
def glutSpecialFunc(func: Callable[..., Any] | None) -> None: ...
def glutSpecialUpFunc(func: Callable[..., Any] | None) -> None: ...
def glutStrokeCharacter(font: int, character: int) -> None: ...
def glutStrokeHeight(font: int) -> float: ...
def glutStrokeLength(font: int, string: str | bytes) -> int: ...
def glutStrokeLengthf(font: int, string: str | bytes) -> float: ...
def glutStrokeString(font: int, string: str | bytes) -> None: ...
def glutStrokeWidth(font: int, character: int) -> int: ...
def glutStrokeWidthf(font: int, character: int) -> float: ...
def glutSwapBuffers() -> None: ...
def glutTabletButtonFunc(func: Callable[..., Any] | None) -> None: ...
def glutTabletMotionFunc(func: Callable[..., Any] | None) -> None: ...
def glutTimerFunc(msecs: int, func: Callable[..., Any] | None, value: int) -> None: ...
def glutUseLayer(layer: int) -> None: ...
def glutVisibilityFunc(func: Callable[..., Any] | None) -> None: ...
def glutWMCloseFunc(func: Callable[..., Any] | None) -> None: ...
def glutWarpPointer(x: int, y: int) -> None: ...
def glutWindowStatusFunc(func: Callable[..., Any] | None) -> None: ...
def glutWireCone(base: float, height: float, slices: int, stacks: int) -> None: ...
def glutWireCube(size: float) -> None: ...
def glutWireCylinder(radius: float, height: float, slices: int, stacks: int) -> None: ...
def glutWireDodecahedron() -> None: ...
def glutWireIcosahedron() -> None: ...
def glutWireOctahedron() -> None: ...
def glutWireRhombicDodecahedron() -> None: ...
def glutWireSierpinskiSponge(num_levels: int, offset: _Array, scale: float) -> None: ...
def glutWireSphere(radius: float, slices: int, stacks: int) -> None: ...
def glutWireTeapot(size: float) -> None: ...
def glutWireTetrahedron() -> None: ...
def glutWireTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None: ...
