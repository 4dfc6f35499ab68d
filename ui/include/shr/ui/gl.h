// OpenGL 3.3 core entry points, resolved by GLVND's libOpenGL for whichever context (GLX
// through GLFW, or EGL) is current.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
