#version 300 es
in vec3 a_position;
in vec3 a_normal;
out vec3 v_normal;
void main() {
    v_normal = a_normal;
    gl_Position = vec4(a_position, 1.0);
}
