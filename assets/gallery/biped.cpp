// The biped (paper, Figure 12: "a Charmander created with a combination of lathes and side-view
// cross-sectional mesh components"). A fire lizard of fourteen parts: side-view sweeps where a shape
// is easiest drawn in profile (body, feet, tail, the two layers of flame) and lathes for the round
// parts (head, eyes, belly, arms, legs). Parented the way it would be posed: head, arms, legs and tail
// hang off the body, the eyes off the head, the flame off the tail's tip. The whole creature turns by
// turning the body.
#include "gallery.hpp"
#include "shapes.hpp"

namespace sf::assets {

namespace {

constexpr glm::vec3 kOrange{0.96f, 0.48f, 0.14f};
constexpr glm::vec3 kCream{0.99f, 0.86f, 0.55f};

}  // namespace

Result<Document> biped() {
    Builder b;

    // The body in side view (x forward, y up), drawn from the neck down the chest and belly, round the
    // seat and up the back: the fold (the automatic central curve's far end) lands under the seat, so
    // rings run across the body from neck to bottom.
    Result<Component> body = sweep("Body",
                                   closedSpline({{0.05, 2.15},
                                                 {0.45, 1.95},
                                                 {0.78, 1.35},
                                                 {0.86, 0.75},
                                                 {0.6, 0.2},
                                                 {0.0, 0.0},
                                                 {-0.6, 0.2},
                                                 {-0.8, 0.8},
                                                 {-0.62, 1.5},
                                                 {-0.35, 2.0}},
                                                12),
                                   80, 48, kOrange);
    if (!body) return body.error();
    body->transform =
        place({0.0f, 0.55f, 0.0f}, {0.0f, -50.0f, 0.0f});  // turned three-quarters to the viewer
    const ComponentId bodyId = b.add(std::move(*body));

    Component belly = lathe("Belly", ellipsoidProfile(1.4, 0.6, 48), 40, 40, kCream);
    belly.lathe.crossSections = {
        {0.5f, polarShape(96, [](double a) { return glm::dvec2(0.3 * std::cos(a), std::sin(a)); })}};
    belly.transform = place({0.66f, 0.3f, 0.0f}, {0.0f, 0.0f, 82.0f});
    belly.parent = bodyId;
    b.add(std::move(belly));

    // The head: a lathe along x from the back of the skull to the snout, a little wider than tall.
    Component head = lathe(
        "Head",
        openSpline(
            {{0.0, 0.0}, {0.12, 0.6}, {0.55, 0.86}, {1.05, 0.78}, {1.45, 0.55}, {1.66, 0.3}, {1.74, 0.0}},
            12),
        70, 48, kOrange);
    head.lathe.crossSections = {
        {0.5f, polarShape(96, [](double a) { return glm::dvec2(0.88 * std::cos(a), std::sin(a)); })}};
    head.lathe.yOffset =
        functionStroke(-0.1, 1.9, 40, [](double x) { return 0.06 * x * x; });  // snout up a touch
    head.lathe.lean = 1.0f;
    head.transform = place({-0.62f, 2.45f, 0.0f}, {0.0f, 0.0f, -4.0f});
    head.parent = bodyId;
    const ComponentId headId = b.add(std::move(head));

    for (int side : {1, -1}) {
        const float s = static_cast<float>(side);
        const bool left = side > 0;

        Component eye = lathe(left ? "Left eye" : "Right eye", ellipsoidProfile(0.44, 0.13, 40), 30, 24,
                              {0.07f, 0.08f, 0.14f});
        eye.transform = place({1.3f, 0.32f, 0.48f * s}, {0.0f, -30.0f * s, 80.0f});
        eye.parent = headId;
        b.add(std::move(eye));

        // Arms from the shoulders, bent at the elbow by the y offset, ending in a round paw.
        Component arm = lathe(
            left ? "Left arm" : "Right arm",
            openSpline(
                {{0.0, 0.0}, {0.05, 0.17}, {0.4, 0.16}, {0.8, 0.13}, {1.0, 0.16}, {1.14, 0.12}, {1.2, 0.0}},
                12),
            50, 24, kOrange);
        arm.lathe.yOffset = functionStroke(-0.1, 1.3, 40, [](double x) {
            return 0.25 * std::max(0.0, x - 0.5) * std::max(0.0, x - 0.5) * 2.0;
        });
        arm.lathe.lean = 1.0f;
        arm.transform = place({0.2f, 1.75f, 0.58f * s}, {0.0f, -35.0f * s, -55.0f});
        arm.parent = bodyId;
        b.add(std::move(arm));

        // Stubby legs and side-view feet with three rounded toes.
        Component leg =
            lathe(left ? "Left leg" : "Right leg", ellipsoidProfile(0.85, 0.36, 40), 36, 32, kOrange);
        leg.transform = place({0.05f, 0.55f, 0.5f * s}, {0.0f, 0.0f, -90.0f});
        leg.parent = bodyId;
        const ComponentId legId = b.add(std::move(leg));

        Result<Component> foot = sweep(left ? "Left foot" : "Right foot",
                                       closedSpline({{0.85, 0.1},
                                                     {0.78, 0.0},
                                                     {0.3, -0.02},
                                                     {-0.3, 0.0},
                                                     {-0.38, 0.15},
                                                     {-0.2, 0.3},
                                                     {0.3, 0.32},
                                                     {0.7, 0.25}},
                                                    10),
                                       50, 32, kOrange);
        if (!foot) return foot.error();
        foot->sweep.crossSections = {{0.5f, polarShape(96, [](double a) {
                                          // Across the foot (B, depth) wider than it is tall, three toes in
                                          // front.
                                          const double toes = 1.0 + 0.1 * std::cos(6.0 * a);
                                          return glm::dvec2(0.7 * std::cos(a), 1.4 * toes * std::sin(a));
                                      })}};
        // In the leg's frame x points down; a quarter turn back about z puts the foot level.
        foot->transform = place({0.82f, 0.05f, 0.0f}, {0.0f, 0.0f, 90.0f});
        foot->parent = legId;
        b.add(std::move(*foot));
    }

    // The tail in side view, drawn from its tip: down the underside to the base, up, and back along the
    // top; the fold lands in the middle of the base. It sweeps back and curls up.
    Result<Component> tail = sweep("Tail",
                                   closedSpline({{-2.25, 1.45},
                                                 {-2.05, 0.95},
                                                 {-1.5, 0.2},
                                                 {-0.8, -0.2},
                                                 {0.1, -0.32},
                                                 {0.2, 0.28},
                                                 {-0.55, 0.3},
                                                 {-1.2, 0.55},
                                                 {-1.85, 1.1},
                                                 {-2.15, 1.52}},
                                                10),
                                   90, 32, kOrange);
    if (!tail) return tail.error();
    tail->transform = place({-0.55f, 0.45f, 0.0f});
    tail->parent = bodyId;
    const ComponentId tailId = b.add(std::move(*tail));

    // The flame on the tip: an outer teardrop and a smaller, brighter one inside it.
    const Polyline flame = closedSpline({{0.0, 1.0},
                                         {0.2, 0.62},
                                         {0.32, 0.25},
                                         {0.2, 0.02},
                                         {0.0, -0.06},
                                         {-0.2, 0.02},
                                         {-0.32, 0.25},
                                         {-0.2, 0.62}},
                                        10);
    Result<Component> outer = sweep("Flame", flame, 50, 32, {1.0f, 0.42f, 0.05f});
    if (!outer) return outer.error();
    outer->transform = place({-2.2f, 1.45f, 0.0f}, {0.0f, 0.0f, 15.0f}, glm::vec3(0.9f));
    outer->parent = tailId;
    const ComponentId flameId = b.add(std::move(*outer));
    Result<Component> inner = sweep("Flame core", flame, 40, 24, {1.0f, 0.88f, 0.3f});
    if (!inner) return inner.error();
    inner->transform = place({0.06f, 0.0f, 0.0f}, {}, glm::vec3(0.62f, 0.7f, 1.15f));
    inner->parent = flameId;
    b.add(std::move(*inner));

    return b.finish();
}

}  // namespace sf::assets
