#pragma once
/// @file commands.hpp
/// Registration of the dermadyn subcommands on the CLI11 application.

#include <CLI/CLI.hpp>
#include <functional>

namespace dermadyn::apps {

/// A subcommand's action, run after parsing; returns the process exit code.
using Action = std::function<int()>;

/// Adds `dermadyn point`; sets `action` when the subcommand is chosen.
void add_point_command(CLI::App& app, Action& action);
/// Adds `dermadyn material list|show|write|export-lsdyna`.
void add_material_command(CLI::App& app, Action& action);
/// Adds `dermadyn export lsdyna CASE.yaml --out DIR`.
void add_export_command(CLI::App& app, Action& action);
/// Adds `dermadyn import lsdyna DECK.k --units U --out DIR`.
void add_import_command(CLI::App& app, Action& action);
/// Adds `dermadyn new SETUP [key=value ...]`.
void add_new_command(CLI::App& app, Action& action);
/// Adds `dermadyn run CASE.yaml|DECK.k [--units U] [--out DIR] [--threads N]`.
void add_run_command(CLI::App& app, Action& action);
/// Adds `dermadyn data metrics|corridor|filter|compare|ranksum`.
void add_data_command(CLI::App& app, Action& action);
/// `dermadyn data reduce` (apps/reduce_command.cpp), a subcommand of `data`.
void add_reduce_command(CLI::App* data, Action& action);
/// Adds `dermadyn fit qlv|damage|compression|weibull`.
void add_fit_command(CLI::App& app, Action& action);

/// Adds `dermadyn study STUDY.yaml --out DIR` and `dermadyn report DIR`.
void add_study_command(CLI::App& app, Action& action);
/// Adds `dermadyn risk --function risk.yaml ...`.
void add_risk_command(CLI::App& app, Action& action);
/// Adds `dermadyn validate [--material M]... [--quick] [--study DIR] --out DIR`.
void add_validate_command(CLI::App& app, Action& action);

} // namespace dermadyn::apps
