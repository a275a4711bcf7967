#include <sketchform/pick/embree_mesh.hpp>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <mutex>
#include <utility>

namespace sf::detail {
namespace {

// One Embree device for the process, made on first use. Builds run on the calling thread and Embree's
// own workers; queries on the caller's thread.
RTCDevice device() {
    static RTCDevice shared = rtcNewDevice(nullptr);
    return shared;
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

EmbreeMesh::EmbreeMesh(const Mesh& mesh) {
    RTCDevice dev = device();
    if (!dev || mesh.empty() || !mesh.topology) return;
    const std::size_t n = mesh.vertexCount();
    positions_.reserve(n + 1);
    positions_.assign(mesh.positions.begin(), mesh.positions.end());
    positions_.emplace_back(0.0f);
    auto addTriangles = [&](const std::vector<std::uint32_t>& indices, std::uint32_t firstNumber) {
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
            const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
            if (a >= n || b >= n || c >= n) continue;
            const glm::vec3 pa = mesh.positions[a], pb = mesh.positions[b], pc = mesh.positions[c];
            if (!finite(pa) || !finite(pb) || !finite(pc)) continue;
            triangles_.insert(triangles_.end(), {a, b, c});
            numbers_.push_back(firstNumber + static_cast<std::uint32_t>(t / 3));
            for (const glm::vec3& p : {pa, pb, pc}) {
                bounds_.lo = bounds_.empty ? p : glm::min(bounds_.lo, p);
                bounds_.hi = bounds_.empty ? p : glm::max(bounds_.hi, p);
                bounds_.empty = false;
            }
        }
    };
    addTriangles(mesh.topology->triangles, 0);
    addTriangles(mesh.capTriangles, static_cast<std::uint32_t>(mesh.topology->triangles.size() / 3));
    if (triangles_.empty()) return;

    RTCScene scene = rtcNewScene(dev);
    RTCGeometry geometry = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions_.data(), 0,
                               sizeof(glm::vec3), n);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                               3 * sizeof(std::uint32_t), triangles_.size() / 3);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene);
    scene_ = scene;
}

EmbreeMesh::~EmbreeMesh() {
    if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
}

EmbreeMesh::EmbreeMesh(EmbreeMesh&& other) noexcept
    : scene_(std::exchange(other.scene_, nullptr)),
      positions_(std::move(other.positions_)),
      triangles_(std::move(other.triangles_)),
      numbers_(std::move(other.numbers_)),
      bounds_(other.bounds_) {}

EmbreeMesh& EmbreeMesh::operator=(EmbreeMesh&& other) noexcept {
    if (this != &other) {
        if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
        scene_ = std::exchange(other.scene_, nullptr);
        positions_ = std::move(other.positions_);
        triangles_ = std::move(other.triangles_);
        numbers_ = std::move(other.numbers_);
        bounds_ = other.bounds_;
    }
    return *this;
}

std::optional<MeshHit> EmbreeMesh::raycast(const Ray& ray, float tMin, float tMax) const {
    if (!scene_ || !finite(ray.origin) || !finite(ray.direction) || !(tMin <= tMax) || !(tMin >= 0.0f))
        return std::nullopt;
    if (!(glm::dot(ray.direction, ray.direction) > 0.0f)) return std::nullopt;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.direction.x;
    rh.ray.dir_y = ray.direction.y;
    rh.ray.dir_z = ray.direction.z;
    rh.ray.tnear = tMin;
    rh.ray.tfar = tMax;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(static_cast<RTCScene>(scene_), &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

    const std::size_t prim = rh.hit.primID;
    const glm::vec3 a = positions_[triangles_[3 * prim]];
    const glm::vec3 b = positions_[triangles_[3 * prim + 1]];
    const glm::vec3 c = positions_[triangles_[3 * prim + 2]];
    MeshHit hit;
    hit.t = rh.ray.tfar;
    hit.triangle = numbers_[prim];
    hit.barycentric = {rh.hit.u, rh.hit.v};
    hit.position = (1.0f - rh.hit.u - rh.hit.v) * a + rh.hit.u * b + rh.hit.v * c;
    const glm::vec3 n = glm::cross(b - a, c - a);  // counter-clockwise: the outward side
    const float length = glm::length(n);
    hit.normal = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    hit.frontFace = glm::dot(ray.direction, hit.normal) < 0.0f;
    return hit;
}

}  // namespace sf::detail
