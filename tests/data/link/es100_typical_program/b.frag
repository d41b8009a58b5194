#version 100
precision mediump float;
uniform sampler2D image;
uniform float time;
varying vec2 v_uv;
void main() { gl_FragColor = texture2D(image, v_uv) * time; }
