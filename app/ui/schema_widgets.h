// Widgets made from the preset schema (scene/schema.h): a key's widget has
// the key's range, enum names and doc (its tooltip, with the unit and range),
// so the window never allows a value the preset reader refuses. An edit that
// breaks a rule across keys (far <= near, toon levels 1) is undone and the
// rule is shown under the widget.
#pragma once

#include <initializer_list>
#include <string_view>

#include "scene/schema.h"

namespace sp::ui {

// The widget of `key` of `spec` on the section struct `section`; `label`
// defaults to the key's name, `extra` is added to the tooltip (a shortcut).
// Returns whether the value changed.
bool keyWidget(const schema::SectionSpec& spec, std::string_view key, void* section, const char* label = nullptr,
               const char* extra = nullptr);

// Every key of the section in declaration order, but those in `skip`.
bool sectionWidgets(const schema::SectionSpec& spec, void* section, std::initializer_list<std::string_view> skip = {});

// The tooltip text of a key: its doc, unit and range.
std::string keyTooltip(const schema::KeySpec& key);

}  // namespace sp::ui
