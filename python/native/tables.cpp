#include "tables.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <unordered_map>

namespace py = pybind11;

namespace ommgps::python {
namespace {

constexpr double kNull = std::numeric_limits<double>::quiet_NaN();

// The vector's storage handed to NumPy: the array's base capsule deletes it.
template <class T>
py::array_t<T> ownedArray(std::vector<T>&& values) {
  auto* heap = new std::vector<T>(std::move(values));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(static_cast<py::ssize_t>(heap->size()), heap->data(), owner);
}

// Texts as a list (None for NULL); repeated values (sources, reasons) share one string.
py::list textList(const std::vector<std::string>& texts, const std::vector<std::uint8_t>& nulls) {
  py::list out(texts.size());
  std::unordered_map<std::string, py::str> interned;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (nulls[i]) {
      out[i] = py::none();
      continue;
    }
    auto it = interned.find(texts[i]);
    if (it == interned.end()) it = interned.emplace(texts[i], py::str(texts[i])).first;
    out[i] = it->second;
  }
  return out;
}

const char* kindName(io::FieldType type) {
  switch (type) {
    case io::FieldType::kReal:
      return "real";
    case io::FieldType::kInteger:
      return "integer";
    case io::FieldType::kString:
      return "string";
    case io::FieldType::kTime:
      return "time";
  }
  return "";
}

py::object valueObject(const io::FieldValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return py::none();
        } else {
          return py::cast(x);
        }
      },
      v);
}

}  // namespace

int ColumnSink::addLayer(const std::string& name, io::GeometryType geometry,
                         const std::vector<io::FieldDef>& fields) {
  Layer layer{name, geometry, {}, {}, {}, {}};
  for (const auto& f : fields) layer.columns.push_back({f, {}, {}, {}, {}});
  layers_.push_back(std::move(layer));
  return static_cast<int>(layers_.size() - 1);
}

void ColumnSink::addPoint(int layer, const Vec3& xyz, const std::vector<io::FieldValue>& values) {
  Layer& l = layers_.at(static_cast<std::size_t>(layer));
  l.x.push_back(xyz.x());
  l.y.push_back(xyz.y());
  l.z.push_back(xyz.z());
  append(l, values);
}

void ColumnSink::addRecord(int layer, const std::vector<io::FieldValue>& values) {
  Layer& l = layers_.at(static_cast<std::size_t>(layer));
  l.x.push_back(kNull);
  l.y.push_back(kNull);
  l.z.push_back(kNull);
  append(l, values);
}

void ColumnSink::append(Layer& layer, const std::vector<io::FieldValue>& values) {
  for (std::size_t i = 0; i < layer.columns.size(); ++i) {
    Column& c = layer.columns[i];
    const io::FieldValue& v = values.at(i);
    const bool null = std::holds_alternative<std::monostate>(v);
    c.nulls.push_back(null);
    switch (c.field.type) {
      case io::FieldType::kReal:
        c.reals.push_back(null ? kNull : std::get<double>(v));
        break;
      case io::FieldType::kInteger:
        c.ints.push_back(null ? 0 : std::get<std::int64_t>(v));
        break;
      case io::FieldType::kString:
      case io::FieldType::kTime:
        c.texts.push_back(null ? std::string() : std::get<std::string>(v));
        break;
    }
  }
}

py::dict ColumnSink::release() {
  py::dict tables;
  for (Layer& l : layers_) {
    py::list columns;
    for (Column& c : l.columns) {
      py::object values;
      if (c.field.type == io::FieldType::kReal) {
        values = ownedArray(std::move(c.reals));
      } else if (c.field.type == io::FieldType::kInteger) {
        values = ownedArray(std::move(c.ints));
      } else {
        values = textList(c.texts, c.nulls);
      }
      columns.append(py::make_tuple(c.field.name, kindName(c.field.type), values,
                                    ownedArray(std::move(c.nulls)).attr("view")("bool")));
    }
    const bool has_z =
        l.geometry == io::GeometryType::kPoint25D || l.geometry == io::GeometryType::kLineString25D;
    py::dict table;
    table["columns"] = columns;
    if (l.geometry == io::GeometryType::kNone) {  // an attributes table: no geometry at all
      table["geometry"] = py::none();
    } else {
      table["geometry"] = py::make_tuple(ownedArray(std::move(l.x)), ownedArray(std::move(l.y)),
                                         ownedArray(std::move(l.z)));
    }
    table["dimensions"] = has_z ? 3 : 2;
    tables[py::str(l.name)] = table;
  }
  layers_.clear();
  return tables;
}

py::dict rowDict(const std::vector<io::FieldDef>& fields,
                 const std::vector<io::FieldValue>& values) {
  py::dict row;
  for (std::size_t i = 0; i < fields.size(); ++i)
    row[py::str(fields[i].name)] = valueObject(values[i]);
  return row;
}

}  // namespace ommgps::python
