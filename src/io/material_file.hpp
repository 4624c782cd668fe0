#pragma once
/// @file material_file.hpp
/// Material files: one law and its parameter set in YAML, keys with units. Any built-in set
/// can be written out and read back bit for bit (numbers in shortest round-trip form).

#include "io/input_error.hpp"
#include "material/material.hpp"

#include <string>
#include <string_view>

namespace dermadyn::io {

/// Reads and validates a material file. Throws InputError (file, line, key, expected, found)
/// for malformed YAML, unknown or missing keys, wrong types and non-physical values.
[[nodiscard]] material::Material read_material_file(const std::string& path);

/// A built-in set by name, or a material file when the argument ends in .yaml or .yml.
/// Throws InputError for either kind of failure.
[[nodiscard]] material::Material resolve_material(const std::string& name_or_file);

/// The material as a commented YAML document that read_material_file accepts.
[[nodiscard]] std::string material_yaml(const material::Material& m);

} // namespace dermadyn::io
