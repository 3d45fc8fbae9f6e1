#version 330 core
// The ID buffer of picking: each object (and light marker) writes its number,
// so a click reads back what is under the cursor, nearest first by the z-buffer.
uniform uint pick_id;

layout(location = 0) out uint id;

void main()
{
    id = pick_id;
}
