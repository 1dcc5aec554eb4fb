#pragma once

#include <optional>
#include <vector>

#include "operator_entity.hpp"

// Selections out of vectors and matrices, configured by params or by upstream's commands. An
// unset selection takes the whole input (upstream started from an empty one).

namespace sot::operators {

/// An optional [start, end) of rows or columns, set by a param or a command; unset, it spans
/// the whole dimension.
struct OptionalRange {
  static void param(ParamSchema& s, const char* name, const char* doc);
  void configure(const Params& p, const char* name);
  void exportTo(Params& p, const char* name) const;
  template <class Host>
  void addCommand(Host& h, const char* command, const char* doc) {
    h.command(command, doc, [this, &h, command](std::int64_t a, std::int64_t b) {
      range = makeRange(a, b, command);
      h.changed();
    });
  }
  Range over(Index size) const { return range ? *range : Range{0, size}; }

  std::optional<Range> range;
};

/// An index set by a param or a command (default 0).
struct IndexSetting {
  static void param(ParamSchema& s, const char* name, const char* doc);
  void configure(const Params& p, const char* name);
  void exportTo(Params& p, const char* name) const;
  template <class Host>
  void addCommand(Host& h, const char* command, const char* doc) {
    h.command(command, doc, [this, &h, command](std::int64_t i) {
      index = makeIndex(i, command);
      h.changed();
    });
  }

  Index index = 0;
};

/// sout = the segments of sin, in order.
struct SelecOfVector : OpBase {
  using In = Vector;
  using Out = Vector;
  static constexpr const char* kType = "Selec_of_vector";
  static constexpr const char* kDoc =
      "Selects segments of a vector: sout = (sin[s0:e0], sin[s1:e1], ...); the whole of sin "
      "until a selection is set (params range or ranges, commands selec and addSelec)";

  static void params(ParamSchema& s);
  void configure(const Params& p);
  void exportParams(Params& p) const;
  template <class Host>
  void addCommands(Host& h) {
    h.command("selec", "Select the segment [start, end) of sin, replacing the selection",
              [this, &h](std::int64_t a, std::int64_t b) {
                ranges_.assign(1, makeRange(a, b, "selec"));
                h.changed();
              });
    h.command("addSelec", "Append the segment [start, end) of sin to the selection",
              [this, &h](std::int64_t a, std::int64_t b) {
                ranges_.push_back(makeRange(a, b, "addSelec"));
                h.changed();
              });
  }
  void operator()(const Vector& x, Vector& y) const;

  std::vector<Range> ranges_;  ///< empty: the whole input
};

/// sout = sin[rows, cols].
struct SelecOfMatrix : OpBase {
  using In = Matrix;
  using Out = Matrix;
  static constexpr const char* kType = "Selec_of_matrix";
  static constexpr const char* kDoc =
      "Selects a block of a matrix: sout = sin[rows, cols]; all rows or columns until set "
      "(params rows and cols, commands selecRows and selecCols)";

  static void params(ParamSchema& s);
  void configure(const Params& p);
  void exportParams(Params& p) const;
  template <class Host>
  void addCommands(Host& h) {
    rows_.addCommand(h, "selecRows", "Select the rows [start, end)");
    cols_.addCommand(h, "selecCols", "Select the columns [start, end)");
  }
  void operator()(const Matrix& x, Matrix& y) const;

  OptionalRange rows_;
  OptionalRange cols_;
};

/// sout = sin[rows, column].
struct SelecColumnOfMatrix : OpBase {
  using In = Matrix;
  using Out = Vector;
  static constexpr const char* kType = "Selec_column_of_matrix";
  static constexpr const char* kDoc =
      "Selects part of a column of a matrix: sout = sin[rows, column]; all rows until set (params "
      "rows and column, commands selecRows and selecCols)";

  static void params(ParamSchema& s);
  void configure(const Params& p);
  void exportParams(Params& p) const;
  template <class Host>
  void addCommands(Host& h) {
    rows_.addCommand(h, "selecRows", "Select the rows [start, end)");
    column_.addCommand(h, "selecCols", "Select the column (upstream's name)");
  }
  void operator()(const Matrix& x, Vector& y) const;

  OptionalRange rows_;
  IndexSetting column_;
};

/// sout = sin[index].
struct ComponentOfVector : OpBase {
  using In = Vector;
  using Out = double;
  static constexpr const char* kType = "Component_of_vector";
  static constexpr const char* kDoc =
      "One component of a vector: sout = sin[index] (param index, command setIndex)";

  static void params(ParamSchema& s);
  void configure(const Params& p) { index_.configure(p, "index"); }
  void exportParams(Params& p) const { index_.exportTo(p, "index"); }
  template <class Host>
  void addCommands(Host& h) {
    index_.addCommand(h, "setIndex", "Set the index of the component");
  }
  void operator()(const Vector& x, double& y) const;

  IndexSetting index_;
};

}  // namespace sot::operators
