// The run (paper, Figure 15: "2-Keyframe Running Animation using Interpolation": keys at t = 0 and
// t = 1, the pose at t = 0.5 generated only from the interpolated data). A runner of thirteen lathes
// in a parent chain (pelvis, torso, head, upper arm, forearm, thigh, shin, foot), keyed on the
// rotations of the joints only, at frames 1 and 13: left leg and right arm forward, then the mirror
// pose. Frame 7 is the passing pose, legs crossing under the body, and no key holds it. Two keys make
// one stride, not a loop (a loop would need the first pose again as a third key), so the timeline
// does not loop.
#include "gallery.hpp"
#include "shapes.hpp"

#include <functional>

namespace sf::assets {

namespace {

constexpr glm::vec3 kSkin{0.93f, 0.72f, 0.58f};
constexpr glm::vec3 kShirt{0.16f, 0.45f, 0.78f};
constexpr glm::vec3 kShorts{0.16f, 0.17f, 0.22f};
constexpr glm::vec3 kShoe{0.85f, 0.18f, 0.15f};

// A limb segment along local x from the joint (x = 0) to the next joint (x = length), rounded at both
// ends so it closes on the axis.
Polyline limb(double length, double r0, double r1) {
    return openSpline({{-0.6 * r0, 0.0},
                       {-0.35 * r0, 0.8 * r0},
                       {0.15 * length, r0},
                       {0.55 * length, 0.5 * (r0 + r1) * 1.05},
                       {length, r1},
                       {length + 0.4 * r1, 0.75 * r1},
                       {length + 0.6 * r1, 0.0}},
                      10);
}

// Joint angles of one pose, degrees. A limb at 0 hangs straight down; positive swings it forward (+x).
struct Pose {
    float leftHip, leftKnee, rightHip, rightKnee;
    float leftShoulder, leftElbow, rightShoulder, rightElbow;
    float torsoTwist;
};

}  // namespace

Result<Document> runCycle() {
    struct Part {
        Component c;
        std::function<float(const Pose&)> angle;  // the z rotation the pose gives this part
    };
    std::vector<Part> parts;
    auto add = [&parts](Component c, std::function<float(const Pose&)> angle) {
        parts.push_back({std::move(c), std::move(angle)});
        return static_cast<ComponentId>(parts.size());
    };

    // The pelvis' frame is the world's (x forward, y up, z to the runner's left): a lathe along x whose
    // rings are wider across the hips than they are tall.
    Polyline hips = ellipsoidProfile(0.55, 0.34, 40);
    for (glm::vec2& p : hips.points) p.x -= 0.275f;
    Component pelvis = lathe("Pelvis", hips, 30, 40, kShorts);
    pelvis.lathe.crossSections = {
        {0.5f, polarShape(96, [](double a) { return glm::dvec2(0.6 * std::cos(a), std::sin(a)); })}};
    pelvis.transform = place({0.0f, 2.2f, 0.0f});
    const ComponentId pelvisId = add(std::move(pelvis), nullptr);

    // The torso stands up from the hips, leaning forward 10 degrees: its x runs up the spine, its y
    // backward, its z to the left. Its x rotation (about the spine) is the twist.
    Component torso = lathe("Torso", limb(1.3, 0.3, 0.4), 60, 40, kShirt);
    torso.lathe.crossSections = {
        {0.5f, polarShape(96, [](double a) { return glm::dvec2(0.62 * std::cos(a), std::sin(a)); })}};
    torso.transform = place({0.0f, 0.1f, 0.0f}, {0.0f, 0.0f, 80.0f});
    torso.parent = pelvisId;
    const ComponentId torsoId = add(std::move(torso), nullptr);

    Component head = lathe("Head", ellipsoidProfile(0.62, 0.29, 48, 0.2), 40, 40, kSkin);
    head.transform = place({1.55f, 0.04f, 0.0f}, {0.0f, 0.0f, 5.0f});
    head.parent = torsoId;
    add(std::move(head), nullptr);

    for (int side : {1, -1}) {
        const bool left = side > 0;
        const float z = 0.32f * static_cast<float>(side);
        // Shoulders, in the torso's frame.
        Component upper =
            lathe(left ? "Left upper arm" : "Right upper arm", limb(0.72, 0.13, 0.1), 40, 24, kShirt);
        upper.transform = place({1.2f, 0.0f, z + 0.13f * static_cast<float>(side)});
        upper.parent = torsoId;
        const ComponentId upperId = add(std::move(upper), [left](const Pose& p) {
            // The torso's x is up: hanging down is 180 degrees, forward (+x world, -y torso) is beyond.
            return 180.0f + (left ? p.leftShoulder : p.rightShoulder);
        });
        Component fore = lathe(left ? "Left forearm" : "Right forearm", limb(0.66, 0.1, 0.08), 36, 24, kSkin);
        fore.transform = place({0.72f, 0.0f, 0.0f});
        fore.parent = upperId;
        add(std::move(fore), [left](const Pose& p) { return left ? p.leftElbow : p.rightElbow; });

        Component thigh = lathe(left ? "Left thigh" : "Right thigh", limb(1.0, 0.19, 0.13), 50, 28, kShorts);
        thigh.transform = place({0.0f, -0.05f, z * 0.62f});
        thigh.parent = pelvisId;
        const ComponentId thighId =
            add(std::move(thigh), [left](const Pose& p) { return -90.0f + (left ? p.leftHip : p.rightHip); });
        Component shin = lathe(left ? "Left shin" : "Right shin", limb(1.0, 0.13, 0.08), 50, 24, kSkin);
        shin.transform = place({1.0f, 0.0f, 0.0f});
        shin.parent = thighId;
        const ComponentId shinId =
            add(std::move(shin), [left](const Pose& p) { return left ? p.leftKnee : p.rightKnee; });
        Component foot =
            lathe(left ? "Left shoe" : "Right shoe", ellipsoidProfile(0.62, 0.13, 40, 0.3), 30, 24, kShoe);
        foot.lathe.crossSections = {{0.5f, ellipse(64, 1.25)}};
        foot.transform = place({1.04f, -0.16f, 0.0f});  // the heel a little behind the ankle
        foot.parent = shinId;
        add(std::move(foot), [](const Pose&) { return 90.0f; });
    }

    // Contact poses: left leg reaching forward, right leg pushing off behind with the heel kicked up,
    // arms swinging opposite the legs; then the mirror image.
    const Pose a{38.0f, -18.0f, -32.0f, -75.0f, -38.0f, 75.0f, 40.0f, 95.0f, 6.0f};
    const Pose b{-32.0f, -75.0f, 38.0f, -18.0f, 40.0f, 95.0f, -38.0f, 75.0f, -6.0f};

    Builder builder;
    for (Part& part : parts) {
        Component& c = part.c;
        auto posed = [&](const Pose& pose) {
            Component p = c;
            if (part.angle) p.transform.rotateDegrees.z = part.angle(pose);
            if (c.name == "Torso") p.transform.rotateDegrees.x = pose.torsoTwist;
            return p;
        };
        const bool animated = part.angle != nullptr || c.name == "Torso";
        if (animated) {
            const Component first = posed(a);
            c.transform = first.transform;
            c.track.keys = {keyOf(first, 1.0f), keyOf(posed(b), 13.0f)};
        }
        builder.add(std::move(c));
    }
    Timeline timeline;
    timeline.startFrame = 1;
    timeline.endFrame = 13;
    timeline.loop = false;
    return builder.finish(timeline);
}

}  // namespace sf::assets
