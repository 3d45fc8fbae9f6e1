#version 330 core
#include "main.frag"
