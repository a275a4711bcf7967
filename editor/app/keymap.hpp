// app/keymap.hpp: the editor's actions, their key bindings, and the bindings file (issue 5, "Keys and
// settings").
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan: keys are this header's own Key enum, and the
// window maps GLFW key codes onto it (one table in the window code). Modal keys of a running tool
// (X/Y/Z axis lock, Enter and Escape in G/S/R, see app/transform_tool.hpp) are the tool's, not bindings.
//
// Rules: each action has at most one chord, and a chord belongs to at most one action. bind() never
// takes a chord from another action silently: it fails and names the owner, and the keybinding editor
// then offers to take it (bindReplacing) or to choose another.
//
// File format (keymap.txt in the config directory, app/paths.hpp), UTF-8 text, one entry a line:
//     sketchform-keymap 1
//     undo = Ctrl+Z
//     grab = none
// The first line that is not blank or a '#' comment must be the header. Action names are
// actionName()'s; chords are written as toString(Chord) writes them, parsed case-insensitively
// ("ctrl+shift+z" reads), and "none" leaves the action unbound. An action the file does not mention
// gets its default binding (so a newer Sketchform's new actions get theirs), unless the file gave
// that chord to another action: then it stays unbound and the load says so in a note.
#pragma once

#include <sketchform/core/result.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sf::editor {

// clang-format off
enum class Key : std::uint8_t {
    None,
    A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
    Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,  // the number row
    F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
    Space, Enter, Escape, Tab, Backspace, Delete, Insert, Home, End, PageUp, PageDown,
    Left, Right, Up, Down,
    Keypad0, Keypad1, Keypad2, Keypad3, Keypad4, Keypad5, Keypad6, Keypad7, Keypad8, Keypad9,
    KeypadDecimal, Minus, Equal, Comma, Period, Slash,
    Count_,  // not a key: the number of keys
};
// clang-format on

// Modifier bits of a chord.
enum Modifier : std::uint8_t { kCtrl = 1, kShift = 2, kAlt = 4, kSuper = 8 };

struct Chord {
    Key key = Key::None;
    std::uint8_t modifiers = 0;  // Modifier bits
    bool operator==(const Chord&) const = default;
};

// "Ctrl+Shift+Z", "Space", "F12", "Keypad1" (modifiers in the order Ctrl, Shift, Alt, Super).
[[nodiscard]] std::string toString(Chord chord);
[[nodiscard]] const char* toString(Key key);
// Reads what toString writes, case-insensitively, also accepting "Control" and "Cmd"/"Meta" for Super,
// spaces around '+', and a single character key ("z", "1", "-"). Fails for an unknown key or modifier,
// a repeated modifier, no key, or Key::None.
[[nodiscard]] Result<Chord> parseChord(std::string_view text);

// clang-format off
enum class Action : std::uint8_t {
    NewLathe, NewSweep, ClearLayer,
    Grab, Scale, Rotate,
    Undo, Redo,
    NewFile, Open, Save, SaveAs, ExportObj, ExportGltf, RenderPng, Quit,
    PlayPause, NextFrame, PreviousFrame, AddKey,
    FrameSelected, ViewFront, ViewSide, ViewTop,
    Delete, Duplicate, Hide, Mirror,
    NextLayer, PreviousLayer, CopyCurve, PasteCurve,
    ReferenceImage, ToggleReference, AdjustReference,
    Count_,  // not an action: the number of actions
};
// clang-format on
inline constexpr std::size_t kActionCount = static_cast<std::size_t>(Action::Count_);

// The stable name written in the file ("new-lathe") and the label shown in menus ("New lathe").
[[nodiscard]] const char* actionName(Action action);
[[nodiscard]] const char* actionLabel(Action action);
[[nodiscard]] std::optional<Action> actionFromName(std::string_view name);

class Keymap {
public:
    // Every action unbound.
    Keymap() = default;
    // The default bindings: N / Shift+N new lathe / sweep, Shift+C clear layer, G S R, Ctrl+Z,
    // Ctrl+Shift+Z, Ctrl+N/O/S, Ctrl+Shift+S, Ctrl+E export OBJ, Ctrl+Shift+E export glTF, F12 render PNG,
    // Ctrl+Q, Space play, Right/Left next/previous frame, I add key, F frame selected, 1/3/7 front/side/top
    // (Blender's numpad keys, on the number row for laptops), Delete, Shift+D duplicate, H hide, Shift+M
    // mirror.
    [[nodiscard]] static Keymap defaults();

    [[nodiscard]] std::optional<Chord> chordFor(Action action) const;
    [[nodiscard]] std::optional<Action> actionFor(Chord chord) const;

    // Binds `chord` to `action` (replacing the action's own old chord). Fails, changing nothing, for
    // Key::None, or when another action has the chord: the message names it ("Ctrl+S is already bound
    // to Save").
    Result<void> bind(Action action, Chord chord);
    // Binds even when another action has the chord; that action becomes unbound and is returned.
    std::optional<Action> bindReplacing(Action action, Chord chord);
    void unbind(Action action);

    bool operator==(const Keymap&) const = default;

private:
    std::array<std::optional<Chord>, kActionCount> chords_{};
};

// The file's text for a keymap: the header, then every action (unbound ones as "none").
[[nodiscard]] std::string serializeKeymap(const Keymap& keymap);

struct ParsedKeymap {
    Keymap keymap;
    std::vector<std::string> notes;  // defaults that could not be applied (their chord was taken)
};
// Parses the file's text. Fails for a missing or unknown header, an unknown action, a line that is
// not "name = chord", a bad chord, an action named twice, or two actions on one chord; the message
// names the line.
[[nodiscard]] Result<ParsedKeymap> parseKeymap(std::string_view text);

struct KeymapLoad {
    Keymap keymap;                   // always usable: the file's, or the defaults
    std::string problem;             // empty, or why the file was not used (and where it was moved)
    std::vector<std::string> notes;  // parseKeymap's notes
};
// Reads the bindings file. No file: the defaults, no problem (a first start). A file that cannot be
// read or parsed: the defaults, and the file is moved to `path` + ".bad" (replacing an older one) so
// nothing the user wrote is lost and the next save does not overwrite it; `problem` says why and where.
[[nodiscard]] KeymapLoad loadKeymap(const std::filesystem::path& path);

// Writes the file atomically (io/atomic_file.hpp), creating its directory if needed.
[[nodiscard]] Result<void> saveKeymap(const Keymap& keymap, const std::filesystem::path& path);

}  // namespace sf::editor
