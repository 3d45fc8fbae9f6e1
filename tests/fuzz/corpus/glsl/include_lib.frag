#version 330 core
#include "lib.glsl"
#  include   "x" // c
#include <y>
