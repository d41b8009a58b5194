#version 100
attribute vec4 position;
attribute vec2 uv;
uniform mat4 mvp;
uniform mediump float time;
varying vec2 v_uv;
void main() { v_uv = uv * time; gl_Position = mvp * position; }
