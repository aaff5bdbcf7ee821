// The integer hash of a pixel behind the march's per-pixel jitter (lowbias32, C. Wellons),
// inserted at raycast.frag.glsl's VP::PixelHash slot. Written in the GLSL that is also C++:
// tests/render_reference.h includes this file with uint as std::uint32_t, so the CPU reference
// hashes with this very code.
uint pixel_hash(uint x, uint y) {
    uint h = x + y * 65536u;
    h ^= h >> 16u;
    h *= 0x7feb352du;
    h ^= h >> 15u;
    h *= 0x846ca68bu;
    h ^= h >> 16u;
    return h;
}
