#include "app/keymap.hpp"

#include <sketchform/io/atomic_file.hpp>

#include <algorithm>
#include <cctype>
#include <system_error>
#include <utility>

namespace sf::editor {
namespace {

struct ActionInfo {
    Action action;
    const char* name;
    const char* label;
    Chord chord;
};

constexpr std::uint8_t kCtrlShift = kCtrl | kShift;

// One table: the order is the Action enum's (checked by the static_assert below), and the file
// lists actions in this order.
constexpr std::array<ActionInfo, kActionCount> kActions{{
    {Action::NewLathe, "new-lathe", "New lathe", {Key::N, 0}},
    {Action::NewSweep, "new-sweep", "New sweep", {Key::N, kShift}},
    {Action::ClearLayer, "clear-layer", "Clear layer", {Key::C, kShift}},
    {Action::Grab, "grab", "Grab (move)", {Key::G, 0}},
    {Action::Scale, "scale", "Scale", {Key::S, 0}},
    {Action::Rotate, "rotate", "Rotate", {Key::R, 0}},
    {Action::Undo, "undo", "Undo", {Key::Z, kCtrl}},
    {Action::Redo, "redo", "Redo", {Key::Z, kCtrlShift}},
    {Action::NewFile, "new-file", "New file", {Key::N, kCtrl}},
    {Action::Open, "open", "Open...", {Key::O, kCtrl}},
    {Action::Save, "save", "Save", {Key::S, kCtrl}},
    {Action::SaveAs, "save-as", "Save as...", {Key::S, kCtrlShift}},
    {Action::ExportObj, "export-obj", "Export OBJ...", {Key::E, kCtrl}},
    {Action::ExportGltf, "export-gltf", "Export glTF...", {Key::E, kCtrlShift}},
    {Action::RenderPng, "render-png", "Render PNG...", {Key::F12, 0}},
    {Action::Quit, "quit", "Quit", {Key::Q, kCtrl}},
    {Action::PlayPause, "play-pause", "Play / pause", {Key::Space, 0}},
    {Action::NextFrame, "next-frame", "Next frame", {Key::Right, 0}},
    {Action::PreviousFrame, "previous-frame", "Previous frame", {Key::Left, 0}},
    {Action::AddKey, "add-key", "Add key", {Key::I, 0}},
    {Action::FrameSelected, "frame-selected", "Frame selected", {Key::F, 0}},
    {Action::ViewFront, "view-front", "Front view", {Key::Num1, 0}},
    {Action::ViewSide, "view-side", "Side view", {Key::Num3, 0}},
    {Action::ViewTop, "view-top", "Top view", {Key::Num7, 0}},
    {Action::Delete, "delete", "Delete", {Key::Delete, 0}},
    {Action::Duplicate, "duplicate", "Duplicate", {Key::D, kShift}},
    {Action::Hide, "hide", "Hide", {Key::H, 0}},
    {Action::Mirror, "mirror", "Mirror", {Key::M, kShift}},
    {Action::NextLayer, "next-layer", "Next canvas layer", {Key::Tab, 0}},
    {Action::PreviousLayer, "previous-layer", "Previous canvas layer", {Key::Tab, kShift}},
    {Action::CopyCurve, "copy-curve", "Copy the layer's curve", {Key::C, kCtrl}},
    {Action::PasteCurve, "paste-curve", "Paste the curve into the layer", {Key::V, kCtrl}},
    {Action::ReferenceImage, "reference-image", "Reference image...", {Key::R, kCtrl}},
    {Action::ToggleReference, "toggle-reference", "Show / hide the reference image", {Key::R, kShift}},
    {Action::AdjustReference,
     "adjust-reference",
     "Adjust the reference image on the canvas",
     {Key::R, kCtrlShift}},
}};

constexpr bool tableInEnumOrder() {
    for (std::size_t i = 0; i < kActions.size(); ++i) {
        if (static_cast<std::size_t>(kActions[i].action) != i) return false;
    }
    return true;
}
static_assert(tableInEnumOrder(), "kActions must list every Action in enum order");

constexpr std::array<const char*, static_cast<std::size_t>(Key::Count_)> kKeyNames{
    "None",    "A",       "B",       "C",         "D",
    "E",       "F",       "G",       "H",         "I",
    "J",       "K",       "L",       "M",         "N",
    "O",       "P",       "Q",       "R",         "S",
    "T",       "U",       "V",       "W",         "X",
    "Y",       "Z",       "0",       "1",         "2",
    "3",       "4",       "5",       "6",         "7",
    "8",       "9",       "F1",      "F2",        "F3",
    "F4",      "F5",      "F6",      "F7",        "F8",
    "F9",      "F10",     "F11",     "F12",       "Space",
    "Enter",   "Escape",  "Tab",     "Backspace", "Delete",
    "Insert",  "Home",    "End",     "PageUp",    "PageDown",
    "Left",    "Right",   "Up",      "Down",      "Keypad0",
    "Keypad1", "Keypad2", "Keypad3", "Keypad4",   "Keypad5",
    "Keypad6", "Keypad7", "Keypad8", "Keypad9",   "KeypadDecimal",
    "Minus",   "Equal",   "Comma",   "Period",    "Slash",
};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::optional<Key> keyFromName(std::string_view name) {
    for (std::size_t k = 1; k < kKeyNames.size(); ++k) {
        if (equalsIgnoringCase(name, kKeyNames[k])) return static_cast<Key>(k);
    }
    // Punctuation as typed.
    if (name == "-") return Key::Minus;
    if (name == "=") return Key::Equal;
    if (name == ",") return Key::Comma;
    if (name == ".") return Key::Period;
    if (name == "/") return Key::Slash;
    if (equalsIgnoringCase(name, "Return")) return Key::Enter;
    if (equalsIgnoringCase(name, "Esc")) return Key::Escape;
    if (equalsIgnoringCase(name, "Del")) return Key::Delete;
    return std::nullopt;
}

std::optional<std::uint8_t> modifierFromName(std::string_view name) {
    if (equalsIgnoringCase(name, "Ctrl") || equalsIgnoringCase(name, "Control")) return kCtrl;
    if (equalsIgnoringCase(name, "Shift")) return kShift;
    if (equalsIgnoringCase(name, "Alt")) return kAlt;
    if (equalsIgnoringCase(name, "Super") || equalsIgnoringCase(name, "Cmd") ||
        equalsIgnoringCase(name, "Meta")) {
        return kSuper;
    }
    return std::nullopt;
}

constexpr std::string_view kHeader = "sketchform-keymap 1";

}  // namespace

const char* toString(Key key) {
    const auto k = static_cast<std::size_t>(key);
    return k < kKeyNames.size() ? kKeyNames[k] : "None";
}

std::string toString(Chord chord) {
    std::string text;
    if (chord.modifiers & kCtrl) text += "Ctrl+";
    if (chord.modifiers & kShift) text += "Shift+";
    if (chord.modifiers & kAlt) text += "Alt+";
    if (chord.modifiers & kSuper) text += "Super+";
    return text + toString(chord.key);
}

Result<Chord> parseChord(std::string_view text) {
    const std::string_view whole = trim(text);
    if (whole.empty()) return fail("a key binding cannot be empty");
    Chord chord;
    std::string_view rest = whole;
    while (true) {
        const std::size_t plus = rest.find('+');
        std::string_view part = trim(rest.substr(0, plus));
        if (plus == std::string_view::npos) {
            const std::optional<Key> key = keyFromName(part);
            if (!key) return fail("'", std::string(whole), "': unknown key '", std::string(part), "'");
            chord.key = *key;
            return chord;
        }
        const std::optional<std::uint8_t> modifier = modifierFromName(part);
        if (!modifier) {
            return fail("'", std::string(whole), "': '", std::string(part),
                        "' is not a modifier (Ctrl, Shift, Alt or Super)");
        }
        if (chord.modifiers & *modifier) {
            return fail("'", std::string(whole), "' names ", std::string(part), " twice");
        }
        chord.modifiers = static_cast<std::uint8_t>(chord.modifiers | *modifier);
        rest = trim(rest.substr(plus + 1));
        if (rest.empty()) return fail("'", std::string(whole), "' has modifiers but no key");
    }
}

const char* actionName(Action action) {
    const auto a = static_cast<std::size_t>(action);
    return a < kActionCount ? kActions[a].name : "unknown";
}

const char* actionLabel(Action action) {
    const auto a = static_cast<std::size_t>(action);
    return a < kActionCount ? kActions[a].label : "Unknown";
}

std::optional<Action> actionFromName(std::string_view name) {
    for (const ActionInfo& info : kActions) {
        if (name == info.name) return info.action;
    }
    return std::nullopt;
}

Keymap Keymap::defaults() {
    Keymap keymap;
    for (const ActionInfo& info : kActions)
        keymap.chords_[static_cast<std::size_t>(info.action)] = info.chord;
    return keymap;
}

std::optional<Chord> Keymap::chordFor(Action action) const {
    const auto a = static_cast<std::size_t>(action);
    return a < kActionCount ? chords_[a] : std::nullopt;
}

std::optional<Action> Keymap::actionFor(Chord chord) const {
    for (std::size_t a = 0; a < kActionCount; ++a) {
        if (chords_[a] == chord) return static_cast<Action>(a);
    }
    return std::nullopt;
}

Result<void> Keymap::bind(Action action, Chord chord) {
    const auto a = static_cast<std::size_t>(action);
    if (a >= kActionCount) return fail("unknown action ", a);
    if (chord.key == Key::None || chord.key >= Key::Count_) return fail("a key binding needs a key");
    const std::optional<Action> owner = actionFor(chord);
    if (owner && *owner != action) {
        return fail(toString(chord), " is already bound to ", actionLabel(*owner),
                    "; unbind it there or choose another key");
    }
    chords_[a] = chord;
    return {};
}

std::optional<Action> Keymap::bindReplacing(Action action, Chord chord) {
    const auto a = static_cast<std::size_t>(action);
    if (a >= kActionCount || chord.key == Key::None || chord.key >= Key::Count_) return std::nullopt;
    std::optional<Action> owner = actionFor(chord);
    if (owner == action) owner.reset();
    if (owner) unbind(*owner);
    chords_[a] = chord;
    return owner;
}

void Keymap::unbind(Action action) {
    const auto a = static_cast<std::size_t>(action);
    if (a < kActionCount) chords_[a].reset();
}

std::string serializeKeymap(const Keymap& keymap) {
    std::string text = "# Sketchform key bindings: one \"action = chord\" a line; \"none\" unbinds.\n";
    text += kHeader;
    text += '\n';
    for (const ActionInfo& info : kActions) {
        const std::optional<Chord> chord = keymap.chordFor(info.action);
        text += info.name;
        text += " = ";
        text += chord ? toString(*chord) : std::string("none");
        text += '\n';
    }
    return text;
}

Result<ParsedKeymap> parseKeymap(std::string_view text) {
    ParsedKeymap parsed;
    std::array<bool, kActionCount> named{};
    bool header = false;
    std::size_t lineNumber = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view raw = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++lineNumber;
        const std::string_view line = trim(raw);
        if (line.empty() || line.front() == '#') continue;
        auto bad = [lineNumber](const auto&... parts) { return fail("line ", lineNumber, ": ", parts...); };
        if (!header) {
            if (line != kHeader) {
                return bad("expected '", std::string(kHeader), "' (the file's first line), found '",
                           std::string(line.substr(0, 60)), "'");
            }
            header = true;
            continue;
        }
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) return bad("expected 'action = chord'");
        const std::string_view name = trim(line.substr(0, equals));
        const std::string_view value = trim(line.substr(equals + 1));
        const std::optional<Action> action = actionFromName(name);
        if (!action) return bad("unknown action '", std::string(name.substr(0, 60)), "'");
        const auto a = static_cast<std::size_t>(*action);
        if (named[a]) return bad("'", std::string(name), "' is bound twice");
        named[a] = true;
        if (equalsIgnoringCase(value, "none")) continue;
        Result<Chord> chord = parseChord(value);
        if (!chord) return bad(chord.error().message);
        const std::optional<Action> owner = parsed.keymap.actionFor(*chord);
        if (owner) {
            return bad(toString(*chord), " is bound to both ", actionName(*owner), " and ",
                       actionName(*action));
        }
        Result<void> bound = parsed.keymap.bind(*action, *chord);
        if (!bound) return bad(bound.error().message);
    }
    if (!header) return fail("the file is empty; expected '", std::string(kHeader), "'");
    // Actions the file does not mention (a newer version's) get their defaults where the chord is free;
    // these come after every line so a later line cannot find its chord taken by a default.
    const Keymap defaults = Keymap::defaults();
    for (std::size_t a = 0; a < kActionCount; ++a) {
        if (named[a]) continue;
        const auto action = static_cast<Action>(a);
        const Chord chord = *defaults.chordFor(action);
        const std::optional<Action> owner = parsed.keymap.actionFor(chord);
        if (owner) {
            parsed.notes.push_back(std::string(actionLabel(action)) + " is unbound: its default " +
                                   toString(chord) + " is bound to " + actionLabel(*owner));
            continue;
        }
        (void)parsed.keymap.bind(action, chord);
    }
    return parsed;
}

KeymapLoad loadKeymap(const std::filesystem::path& path) {
    KeymapLoad load{Keymap::defaults(), {}, {}};
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && !ec) return load;
    constexpr std::size_t kMaxKeymapBytes = std::size_t{1} << 20;
    Result<std::string> text = readFile(path, kMaxKeymapBytes);
    std::string problem;
    if (!text) {
        problem = text.error().message;
    } else {
        Result<ParsedKeymap> parsed = parseKeymap(*text);
        if (parsed) {
            load.keymap = parsed->keymap;
            load.notes = std::move(parsed->notes);
            return load;
        }
        problem = path.string() + ": " + parsed.error().message;
    }
    std::filesystem::path bad = path;
    bad += ".bad";
    std::filesystem::rename(path, bad, ec);
    load.problem = "using the default key bindings: " + problem +
                   (ec ? " (and the file could not be moved aside: " + ec.message() + ")"
                       : " (the file was kept as " + bad.string() + ")");
    return load;
}

Result<void> saveKeymap(const Keymap& keymap, const std::filesystem::path& path) {
    std::error_code ec;
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) return fail("cannot create ", path.parent_path().string(), ": ", ec.message());
    }
    return writeFileAtomically(path, serializeKeymap(keymap));
}

}  // namespace sf::editor
