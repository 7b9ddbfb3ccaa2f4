#include "nb/ops/random_points.h"

#include <cmath>
#include <random>

#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

// Uniform in [0, 1) from the top 53 bits: the distribution classes of <random> are not
// specified bit-exactly, so the same seed could give different points elsewhere.
class UnitRandom {
public:
    explicit UnitRandom(std::uint64_t seed) : _engine(seed) {}
    double next() { return static_cast<double>(_engine() >> 11) * 0x1.0p-53; }
    double symmetric() { return 2.0 * next() - 1.0; }  // [-1, 1)

private:
    std::mt19937_64 _engine;
};

Vec3 inBall(UnitRandom& rng) {
    for (;;) {
        Vec3 p{rng.symmetric(), rng.symmetric(), rng.symmetric()};
        if (p.x * p.x + p.y * p.y + p.z * p.z <= 1.0) {
            return p;
        }
    }
}

Vec3 onSphere(UnitRandom& rng) {
    for (;;) {
        const Vec3 p = inBall(rng);
        const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        if (len > 1e-3) {  // far from the centre, so normalizing is well conditioned
            return {p.x / len, p.y / len, p.z / len};
        }
    }
}

Vec3 inDisc(UnitRandom& rng) {
    for (;;) {
        Vec3 p{rng.symmetric(), rng.symmetric(), 0.0};
        if (p.x * p.x + p.y * p.y <= 1.0) {
            return p;
        }
    }
}

}  // namespace

RandomPointsResult randomPoints(const RandomPointsParams& params) {
    RandomPointsResult result;
    std::int64_t count = params.count;
    double radius = params.radius;
    if (count < 0) {
        result.message = "point count " + std::to_string(count) + " is negative; using 0";
        count = 0;
    } else if (count > kMaxRandomPoints) {
        result.message = "point count " + std::to_string(count) + " is capped at " +
                         std::to_string(kMaxRandomPoints);
        count = kMaxRandomPoints;
    }
    if (!std::isfinite(radius) || radius <= 0.0 || radius > 1e12) {
        if (!result.message.empty()) {
            result.message += "; ";
        }
        result.message += "radius " + std::to_string(radius) + " is not in (0, 1e12]; using 1";
        radius = 1.0;
    }

    UnitRandom rng(params.seed);
    PolyMesh& mesh = result.mesh;
    mesh.positions.reserve(static_cast<std::size_t>(count));
    // Doubles are exact rationals already: only paraboloid heights need exact text.
    const bool paraboloid = params.domain == PointDomain::Paraboloid;
    if (paraboloid) {
        mesh.exact.reserve(static_cast<std::size_t>(count));
    }
    const std::string exactRadius = rational::fromDouble(radius);
    for (std::int64_t i = 0; i < count; ++i) {
        Vec3 p;
        switch (params.domain) {
            case PointDomain::Box:
                p = {rng.symmetric(), rng.symmetric(), rng.symmetric()};
                break;
            case PointDomain::Ball:
                p = inBall(rng);
                break;
            case PointDomain::Sphere:
                p = onSphere(rng);
                break;
            case PointDomain::Hemisphere:
                p = onSphere(rng);
                p.z = std::fabs(p.z);
                break;
            case PointDomain::Disc:
            case PointDomain::Paraboloid:
                p = inDisc(rng);
                break;
        }
        p = {p.x * radius, p.y * radius, p.z * radius};
        if (paraboloid) {
            // Exactly on the paraboloid, so lifting-map demonstrations stay exact.
            ExactPoint3 e = rational::exactFromDoubles(p);
            const std::string r2 =
                rational::add(rational::multiply(e.x, e.x), rational::multiply(e.y, e.y));
            e.z = rational::divide(r2, exactRadius);
            p.z = rational::toDouble(e.z);
            mesh.exact.push_back(std::move(e));
        }
        mesh.positions.push_back(p);
    }
    return result;
}

}  // namespace nb::ops
