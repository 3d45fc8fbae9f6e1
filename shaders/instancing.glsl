// Instances ([objects.instances]): copy i of nx ny nz, at grid cell
// (a, b, c) = (i mod nx, (i / nx) mod ny, i / (nx ny)), is moved in world space by
//   offset = ((a, b, c) - (count - 1) / 2) * spacing
// so that the grid is centred on the object. One instanced draw call draws them all.
#if INSTANCED
uniform ivec3 instance_count;  // nx, ny, nz
uniform vec3 instance_spacing; // sx, sy, sz

vec3 instanceOffset()
{
    int i = gl_InstanceID;
    ivec3 cell = ivec3(i % instance_count.x, (i / instance_count.x) % instance_count.y,
                       i / (instance_count.x * instance_count.y));
    return (vec3(cell) - 0.5 * vec3(instance_count - 1)) * instance_spacing;
}
#else
vec3 instanceOffset()
{
    return vec3(0.0);
}
#endif
