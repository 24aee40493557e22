#pragma once
// The one way project code includes OpenGL: glad's 4.3 core loader.
#include <glad/gl.h>
