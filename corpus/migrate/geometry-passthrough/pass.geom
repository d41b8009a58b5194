#version 120
#extension GL_EXT_geometry_shader4 : enable
// Pass-through geometry shader in the EXT_geometry_shader4 form: every
// triangle is emitted unchanged.

void main()
{
    for (int i = 0; i < gl_VerticesIn; i++)
    {
        gl_FrontColor = gl_FrontColorIn[i];
        gl_Position = gl_PositionIn[i];
        EmitVertex();
    }
    EndPrimitive();
}
