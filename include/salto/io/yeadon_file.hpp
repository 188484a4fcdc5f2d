// Yeadon measurement files and configuration files (YAML `name: value` lines, the yeadon
// package's formats; docs/bodies-yeadon.md), loaded with validation at the boundary. Every
// rejected file gives exactly one DiveFileError "FILE:LINE: KEY: problem" naming the file, the
// line and the measurement.
#pragma once

#include <map>
#include <string>

#include "salto/io/dive_file.hpp"
#include "salto/yeadon/body.hpp"

namespace salto::io {

/// The measurements of a Yeadon measurement file's text: the 95 measurements, each a number >= 0
/// multiplied by the required, positive `measurementconversionfactor` to give metres, and the
/// optional `totalmass` (kg; a value <= 0 means none, as in the package). `name` labels the
/// messages. Throws DiveFileError for text that is not one YAML mapping, a key that is repeated
/// or unknown (with the closest name), a measurement missing (line 1), a value that is not a
/// finite number or is negative, or a missing or non-positive conversion factor. Does not check
/// what Build checks (whether the measurements form solids).
yeadon::Measurements ParseYeadonMeasurements(const std::string& text, const std::string& name);

/// Reads the measurement file at `path` ("-" reads standard input, named "<stdin>"), parses it
/// and builds the body (yeadon::Build). A yeadon::MeasurementError becomes a DiveFileError at
/// that measurement's line and key. Throws DiveFileError (line 0) for a file that cannot be read
/// or is larger than 4 MiB; an invalid `options` (Options::mass_kg) throws std::invalid_argument
/// as yeadon::Build does.
yeadon::Body LoadYeadonBody(const std::string& path, const yeadon::Options& options);

/// The same for a measurement file's text already read; `name` labels the messages.
yeadon::Body ParseYeadonBody(const std::string& text, const std::string& name,
                             const yeadon::Options& options);

/// The configuration of a Yeadon configuration file's text (the package's CFG file): all 21
/// variables of yeadon::ConfigurationNames(), each a finite number, in radians, and no other key.
/// Throws DiveFileError like ParseYeadonMeasurements. The package's bounds on the angles are not
/// imposed (it only warns about them).
std::map<std::string, double> ParseYeadonConfiguration(const std::string& text,
                                                       const std::string& name);

}  // namespace salto::io
