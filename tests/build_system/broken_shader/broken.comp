#version 460
layout(local_size_x = 1) in;

void main() {
    float x = 1.0;
    x = undefined_name * 2.0; // line 6: the error the build must report
}
