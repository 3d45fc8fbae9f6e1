#include "scene/animation.h"

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

// v turned by `radians` about the unit axis k: v cos + (k x v) sin + k (k . v)(1 - cos).
Vec3 rotateAbout(const Vec3& v, Vec3 k, double radians) {
    const double len = std::sqrt(double(k[0]) * k[0] + double(k[1]) * k[1] + double(k[2]) * k[2]);
    if (len == 0.0) return v;
    const double kx = k[0] / len, ky = k[1] / len, kz = k[2] / len;
    const double c = std::cos(radians), s = std::sin(radians);
    const double dot = kx * v[0] + ky * v[1] + kz * v[2];
    const double cx = ky * v[2] - kz * v[1], cy = kz * v[0] - kx * v[2], cz = kx * v[1] - ky * v[0];
    return {float(v[0] * c + cx * s + kx * dot * (1.0 - c)), float(v[1] * c + cy * s + ky * dot * (1.0 - c)),
            float(v[2] * c + cz * s + kz * dot * (1.0 - c))};
}

Vec3 orbit(const Vec3& p, const Vec3& centre, const Vec3& axis, double radians) {
    const Vec3 off{p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    const Vec3 r = rotateAbout(off, axis, radians);
    return {centre[0] + r[0], centre[1] + r[1], centre[2] + r[2]};
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double animationTime(const AnimationSettings& a, long long frame) { return double(frame) / double(a.fps); }

int animationFrameCount(const AnimationSettings& a) {
    if (a.duration <= 0.0f) return 0;
    return std::max(1, int(std::lround(double(a.duration) * double(a.fps))));
}

double shaderTime(const AnimationSettings& a, double t) { return a.time ? t : 0.0; }

Scene animatedScene(const Scene& scene, double t) {
    const AnimationSettings& a = scene.animation;
    if (a.duration <= 0.0f) return scene;
    Scene out = scene;
    const double cycles = t / double(a.duration);
    if (a.camera == CameraTrack::Turntable)
        out.camera.position = orbit(scene.camera.position, scene.camera.target, scene.camera.up,
                                    2.0 * kPi * double(a.turns) * cycles);
    if (a.light.orbit && size_t(a.light.index) < out.lights.size()) {
        Light& l = out.lights[size_t(a.light.index)];
        l.position = orbit(l.position, scene.camera.target, scene.camera.up, 2.0 * kPi * double(a.light.turns) * cycles);
    }
    for (const auto& [index, track] : a.objects) {
        if (index < 0 || size_t(index) >= out.objects.size()) continue;
        Vec3& r = out.objects[size_t(index)].transform.rotate;
        for (int i = 0; i < 3; ++i) r[i] = float(double(r[i]) + double(track.rotate_per_second[i]) * t);
    }
    return out;
}

}  // namespace sp
