#include "selection_ops.hpp"

namespace sot::operators {

void OptionalRange::param(ParamSchema& s, const char* name, const char* doc) {
  s.add(name, ParamType::Vector, doc).size(2).atLeast(0);
}

void OptionalRange::configure(const Params& p, const char* name) {
  if (p.has(name)) range = rangeFromVector(p.getVector(name), std::string("param ") + name);
}

void OptionalRange::exportTo(Params& p, const char* name) const {
  if (range) p.set(name, rangeToVector(*range));
}

void IndexSetting::param(ParamSchema& s, const char* name, const char* doc) {
  s.add(name, ParamType::Int, doc).byDefault(std::int64_t{0}).atLeast(0);
}

void IndexSetting::configure(const Params& p, const char* name) {
  if (p.has(name)) index = makeIndex(p.getInt(name), std::string("param ") + name);
}

void IndexSetting::exportTo(Params& p, const char* name) const {
  p.set(name, static_cast<std::int64_t>(index));
}

// --- Selec_of_vector ----------------------------------------------------------------------------

void SelecOfVector::params(ParamSchema& s) {
  s.add("range", ParamType::Vector, "One segment [start, end) of sin").size(2).atLeast(0);
  s.add("ranges", ParamType::Matrix, "Segments, one [start, end) per row, stacked in order")
      .shape(-1, 2)
      .atLeast(0);
}

void SelecOfVector::configure(const Params& p) {
  if (p.has("range") && p.has("ranges")) {
    throw Error(ErrorCode::InvalidArgument, "params range and ranges: give only one of them");
  }
  if (p.has("range")) ranges_.assign(1, rangeFromVector(p.getVector("range"), "param range"));
  if (p.has("ranges")) ranges_ = rangesFromMatrix(p.getMatrix("ranges"), "param ranges");
}

void SelecOfVector::exportParams(Params& p) const {
  if (ranges_.empty()) return;
  Matrix m(static_cast<Index>(ranges_.size()), 2);
  for (std::size_t i = 0; i < ranges_.size(); ++i) {
    m.row(static_cast<Index>(i)) = rangeToVector(ranges_[i]).transpose();
  }
  p.set("ranges", m);
}

void SelecOfVector::operator()(const Vector& x, Vector& y) const {
  if (ranges_.empty()) {
    y = x;
    return;
  }
  Index total = 0;
  for (const Range& r : ranges_) {
    if (!requireRange("sin", x.size(), r)) return;
    total += r.size();
  }
  y.resize(total);
  Index k = 0;
  for (const Range& r : ranges_) {
    y.segment(k, r.size()) = x.segment(r.start, r.size());
    k += r.size();
  }
}

// --- Selec_of_matrix ----------------------------------------------------------------------------

void SelecOfMatrix::params(ParamSchema& s) {
  OptionalRange::param(s, "rows", "Rows [start, end) (default: all)");
  OptionalRange::param(s, "cols", "Columns [start, end) (default: all)");
}

void SelecOfMatrix::configure(const Params& p) {
  rows_.configure(p, "rows");
  cols_.configure(p, "cols");
}

void SelecOfMatrix::exportParams(Params& p) const {
  rows_.exportTo(p, "rows");
  cols_.exportTo(p, "cols");
}

void SelecOfMatrix::operator()(const Matrix& x, Matrix& y) const {
  const Range r = rows_.over(x.rows());
  const Range c = cols_.over(x.cols());
  if (!requireRange("sin", x.rows(), r, "rows") || !requireRange("sin", x.cols(), c, "columns")) {
    return;
  }
  y = x.block(r.start, c.start, r.size(), c.size());
}

// --- Selec_column_of_matrix ---------------------------------------------------------------------

void SelecColumnOfMatrix::params(ParamSchema& s) {
  OptionalRange::param(s, "rows", "Rows [start, end) (default: all)");
  IndexSetting::param(s, "column", "The column");
}

void SelecColumnOfMatrix::configure(const Params& p) {
  rows_.configure(p, "rows");
  column_.configure(p, "column");
}

void SelecColumnOfMatrix::exportParams(Params& p) const {
  rows_.exportTo(p, "rows");
  column_.exportTo(p, "column");
}

void SelecColumnOfMatrix::operator()(const Matrix& x, Vector& y) const {
  const Range r = rows_.over(x.rows());
  const Index c = column_.index;
  if (!requireRange("sin", x.rows(), r, "rows") ||
      !requireRange("sin", x.cols(), {c, c + 1}, "columns")) {
    return;
  }
  y = x.col(c).segment(r.start, r.size());
}

// --- Component_of_vector ------------------------------------------------------------------------

void ComponentOfVector::params(ParamSchema& s) {
  IndexSetting::param(s, "index", "The index of the component");
}

void ComponentOfVector::operator()(const Vector& x, double& y) const {
  const Index i = index_.index;
  if (!requireRange("sin", x.size(), {i, i + 1})) return;
  y = x(i);
}

}  // namespace sot::operators
