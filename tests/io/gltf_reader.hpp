// tests/io/gltf_reader.hpp: reads back what the glTF exporter wrote (a .glb, or a .gltf with its
// .bin), independently of the exporter's own code: the JSON through rapidjson's DOM, the accessors
// through their buffer views. Failures are gtest failures (ADD_FAILURE) and empty results.
#pragma once

// rapidjson in a namespace of its own, away from the copies compiled into sf_io (see io/gltf.cpp).
#define RAPIDJSON_NAMESPACE sketchform_test_rapidjson
#define RAPIDJSON_NAMESPACE_BEGIN namespace sketchform_test_rapidjson {
#define RAPIDJSON_NAMESPACE_END }
#include <rapidjson/document.h>

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace sf::test {

namespace rj = sketchform_test_rapidjson;

struct Gltf {
    rj::Document json;
    std::string bin;
    bool ok = false;

    [[nodiscard]] const rj::Value& at(const char* array, std::size_t i) const {
        return json[array][static_cast<rj::SizeType>(i)];
    }
    [[nodiscard]] std::size_t count(const char* array) const {
        return json.HasMember(array) ? json[array].Size() : 0;
    }

    // An accessor's elements as floats (any component type), `components` per element.
    [[nodiscard]] std::vector<float> floats(std::size_t accessor, int* components = nullptr) const {
        const rj::Value& a = at("accessors", accessor);
        const rj::Value& view = at("bufferViews", a["bufferView"].GetUint());
        const std::string type = a["type"].GetString();
        const int n = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
        if (components) *components = n;
        const std::size_t offset = view.HasMember("byteOffset") ? view["byteOffset"].GetUint64() : 0;
        const std::size_t count = a["count"].GetUint64();
        const int componentType = a["componentType"].GetInt();
        const std::size_t size = componentType == 5126 || componentType == 5125 ? 4 : 2;
        std::vector<float> out(count * static_cast<std::size_t>(n));
        if (offset + out.size() * size > bin.size() || out.size() * size > view["byteLength"].GetUint64()) {
            ADD_FAILURE() << "accessor " << accessor << " runs past its buffer view";
            return {};
        }
        const char* data = bin.data() + offset;
        for (std::size_t i = 0; i < out.size(); ++i) {
            if (componentType == 5126) {
                std::memcpy(&out[i], data + 4 * i, 4);
            } else if (componentType == 5125) {
                std::uint32_t v = 0;
                std::memcpy(&v, data + 4 * i, 4);
                out[i] = static_cast<float>(v);
            } else {
                std::uint16_t v = 0;
                std::memcpy(&v, data + 2 * i, 2);
                out[i] = static_cast<float>(v);
            }
        }
        return out;
    }
    [[nodiscard]] std::vector<glm::vec3> vec3s(std::size_t accessor) const {
        const std::vector<float> f = floats(accessor);
        std::vector<glm::vec3> out(f.size() / 3);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
        return out;
    }
    [[nodiscard]] std::vector<glm::vec2> vec2s(std::size_t accessor) const {
        const std::vector<float> f = floats(accessor);
        std::vector<glm::vec2> out(f.size() / 2);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[2 * i], f[2 * i + 1]};
        return out;
    }
    [[nodiscard]] std::vector<std::uint32_t> indices(std::size_t accessor) const {
        const std::vector<float> f = floats(accessor);
        return {f.begin(), f.end()};
    }

    // The node whose name is `name` (the first), or nullopt.
    [[nodiscard]] std::optional<std::size_t> node(const std::string& name) const {
        for (std::size_t i = 0; i < count("nodes"); ++i) {
            if (name == at("nodes", i)["name"].GetString()) return i;
        }
        return std::nullopt;
    }
    // The nodes with a mesh that draw component `name` (extras.component).
    [[nodiscard]] std::vector<std::size_t> meshNodes(const std::string& name) const {
        std::vector<std::size_t> out;
        for (std::size_t i = 0; i < count("nodes"); ++i) {
            const rj::Value& n = at("nodes", i);
            if (n.HasMember("mesh") && n.HasMember("extras") && n["extras"].HasMember("component") &&
                name == n["extras"]["component"].GetString()) {
                out.push_back(i);
            }
        }
        return out;
    }
    // The channels of the first animation that target `node` along `path`; the sampler's index.
    [[nodiscard]] std::optional<std::size_t> channel(std::size_t node, const char* path) const {
        if (count("animations") == 0) return std::nullopt;
        const rj::Value& animation = at("animations", 0);
        for (const rj::Value& c : animation["channels"].GetArray()) {
            if (c["target"]["node"].GetUint64() == node &&
                std::string(path) == c["target"]["path"].GetString()) {
                return c["sampler"].GetUint64();
            }
        }
        return std::nullopt;
    }
    [[nodiscard]] std::size_t channelCount() const {
        return count("animations") == 0 ? 0 : at("animations", 0)["channels"].Size();
    }

    // A sampler's value at time t (LINEAR: interpolated componentwise; STEP: held), `n` values.
    [[nodiscard]] std::vector<float> sample(std::size_t sampler, float t) const {
        const rj::Value& s = at("animations", 0)["samplers"][static_cast<rj::SizeType>(sampler)];
        const std::vector<float> times = floats(s["input"].GetUint64());
        const std::vector<float> values = floats(s["output"].GetUint64());
        const std::size_t n = values.size() / times.size();
        const bool step =
            s.HasMember("interpolation") && std::string("STEP") == s["interpolation"].GetString();
        std::size_t k = 0;
        while (k + 1 < times.size() && times[k + 1] <= t) ++k;
        std::vector<float> out(values.begin() + static_cast<std::ptrdiff_t>(k * n),
                               values.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
        if (!step && k + 1 < times.size() && t > times[k]) {
            const float u = (t - times[k]) / (times[k + 1] - times[k]);
            for (std::size_t c = 0; c < n; ++c) out[c] += u * (values[(k + 1) * n + c] - out[c]);
        }
        return out;
    }
};

inline std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint32_t u32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    if (at + 4 <= bytes.size()) std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// Reads a .glb (checking its header and chunks) or a .gltf and the .bin its buffer names.
inline Gltf readGltf(const std::filesystem::path& path) {
    Gltf g;
    const std::string bytes = readBytes(path);
    std::string json;
    if (path.extension() == ".glb") {
        EXPECT_EQ(u32At(bytes, 0), 0x46546C67u) << "magic";
        EXPECT_EQ(u32At(bytes, 4), 2u) << "version";
        EXPECT_EQ(u32At(bytes, 8), bytes.size()) << "the header's length is the file's";
        const std::uint32_t jsonLength = u32At(bytes, 12);
        EXPECT_EQ(u32At(bytes, 16), 0x4E4F534Au) << "the first chunk is JSON";
        EXPECT_EQ(jsonLength % 4, 0u);
        json = bytes.substr(20, jsonLength);
        const std::size_t binAt = 20 + jsonLength;
        if (binAt < bytes.size()) {
            const std::uint32_t binLength = u32At(bytes, binAt);
            EXPECT_EQ(u32At(bytes, binAt + 4), 0x004E4942u) << "the second chunk is BIN";
            EXPECT_EQ(binLength % 4, 0u);
            EXPECT_EQ(binAt + 8 + binLength, bytes.size());
            g.bin = bytes.substr(binAt + 8, binLength);
        }
    } else {
        json = bytes;
    }
    g.json.Parse(json.c_str(), json.size());
    if (g.json.HasParseError() || !g.json.IsObject()) {
        ADD_FAILURE() << path << " is not JSON";
        return g;
    }
    if (path.extension() == ".gltf" && g.count("buffers") > 0) {
        std::string uri = g.at("buffers", 0)["uri"].GetString(), name;
        for (std::size_t i = 0; i < uri.size(); ++i) {
            if (uri[i] == '%' && i + 2 < uri.size()) {
                name += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
                i += 2;
            } else {
                name += uri[i];
            }
        }
        g.bin = readBytes(path.parent_path() / name);
    }
    if (g.count("buffers") > 0) {
        EXPECT_GE(g.bin.size(), g.at("buffers", 0)["byteLength"].GetUint64());
    }
    g.ok = true;
    return g;
}

}  // namespace sf::test
