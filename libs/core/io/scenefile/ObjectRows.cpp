#include "core/io/scenefile/ObjectRows.h"

#include <algorithm>
#include <cmath>

#include "core/io/SceneFile.h"
#include "core/io/scenefile/RowChecksum.h"
#include "core/io/scenefile/SceneDb.h"
#include "core/scene/InstanceRotation.h"

namespace oe::scenefile {
namespace {

// An instances row as stored: id, type name, x y z yaw pitch roll scale, seed, qx qy qz qw.
struct InstanceRow {
  int64_t id = 0, seed = 0;
  std::string_view type;
  double v[7] = {};
  bool exact = false;  // q holds the exact rotation
  double q[4] = {};
};

int64_t rowChecksum(const InstanceRow& r) {
  RowChecksum h;
  h.addInt(r.id).addText(r.type);
  for (double x : r.v) h.addReal(x);
  h.addInt(r.seed);
  if (!r.exact) return h.addNull().value();
  for (double x : r.q) h.addReal(x);
  return h.value();
}

InstanceRow rowOf(const Instance& i, const std::string& typeName) {
  glm::vec3 e = instanceEuler(i.rotation);
  InstanceRow r{i.id, i.seed, typeName};
  double v[7] = {i.position.x, i.position.y, i.position.z, e.x, e.y, e.z, i.scale};
  std::copy(v, v + 7, r.v);
  // The exact rotation too (yaw, pitch, roll are for people and other tools).
  r.exact = true;
  double q[4] = {i.rotation.x, i.rotation.y, i.rotation.z, i.rotation.w};
  std::copy(q, q + 4, r.q);
  return r;
}

Status writeCatalog(sqlite3* db, const Scene& o) {
  Stmt ref = prepare(db, "INSERT OR REPLACE INTO model_refs(name, path) VALUES(?, ?)");
  Stmt meta = prepare(db, "INSERT OR REPLACE INTO meta(key, value) VALUES('catalog', ?)");
  if (!ref || !meta) return Error{dbError(db, "cannot prepare the model statements")};
  std::string catalog = o.catalog.toJson(true);
  sqlite3_bind_text(meta.get(), 1, catalog.c_str(), int(catalog.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(meta.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write the model catalog")};
  for (const ModelType& t : o.catalog.types()) {
    if (t.source.kind != ModelSourceSpec::Kind::File) continue;
    sqlite3_reset(ref.get());
    sqlite3_bind_text(ref.get(), 1, t.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(ref.get(), 2, t.source.path.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(ref.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write a model reference")};
  }
  return {};
}

Status putInstance(sqlite3* db, sqlite3_stmt* put, const InstanceRow& r) {
  sqlite3_reset(put);
  sqlite3_bind_int64(put, 1, r.id);
  sqlite3_bind_text(put, 2, r.type.data(), int(r.type.size()), SQLITE_STATIC);
  for (int k = 0; k < 7; ++k) sqlite3_bind_double(put, 3 + k, r.v[k]);
  sqlite3_bind_int64(put, 10, r.seed);
  for (int k = 0; k < 4; ++k) sqlite3_bind_double(put, 11 + k, r.q[k]);
  sqlite3_bind_int64(put, 15, rowChecksum(r));
  if (sqlite3_step(put) != SQLITE_DONE) return Error{dbError(db, "cannot write an instance")};
  return {};
}

}  // namespace

Status writeObjects(sqlite3* db, const Scene& o, bool onlyUnsaved) {
  std::string err;
  if (!exec(db, onlyUnsaved ? "DELETE FROM model_refs;" : "DELETE FROM instances; DELETE FROM model_refs;",
            &err))
    return Error{"cannot write the models: " + err};
  if (Status s = writeCatalog(db, o); !s) return s;
  Stmt put = prepare(db,
                     "INSERT OR REPLACE INTO instances(id, type, x, y, z, yaw, pitch, roll, scale, seed, "
                     "qx, qy, qz, qw, crc) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Stmt del = prepare(db, "DELETE FROM instances WHERE id = ?");
  if (!put || !del) return Error{dbError(db, "cannot prepare the model statements")};
  if (onlyUnsaved)
    for (uint32_t id : o.instances.removedIds()) {
      sqlite3_reset(del.get());
      sqlite3_bind_int64(del.get(), 1, id);
      if (sqlite3_step(del.get()) != SQLITE_DONE) return Error{dbError(db, "cannot delete an instance")};
    }
  auto writeOne = [&](const Instance& i) {
    return putInstance(db, put.get(), rowOf(i, o.catalog[i.type].name));
  };
  if (onlyUnsaved) {
    for (uint32_t id : o.instances.unsavedIds())
      if (const Instance* i = o.instances.find(id))
        if (Status st = writeOne(*i); !st) return st;
  } else {
    for (const Instance& i : o.instances.all())
      if (Status st = writeOne(i); !st) return st;
  }
  return {};
}

namespace {

std::string readCatalog(sqlite3* db, Scene& out) {
  Stmt m = prepare(db, "SELECT value FROM meta WHERE key = 'catalog'");
  if (!m) return sqlite3_errmsg(db);
  if (sqlite3_step(m.get()) != SQLITE_ROW) return "";
  if (sqlite3_column_type(m.get(), 0) != SQLITE_TEXT) return "the model catalog is not text";
  if (Status s = out.catalog.addJson(std::string(columnText(m.get(), 0))); !s)
    return "its model catalog: " + s.error();
  return "";
}

// Checks one row against the rules of docs/formats/oescene.md and makes its instance.
std::string instanceOf(const InstanceRow& r, const std::vector<std::string>& names, const Box& bounds,
                       Instance& inst) {
  if (r.id < 1 || r.id >= (int64_t(1) << 31)) return "an instance id is out of range";
  if (r.seed < 0 || r.seed > int64_t(UINT32_MAX)) return "an instance seed is out of range";
  auto it = std::find(names.begin(), names.end(), r.type);
  if (it == names.end())
    return "an instance refers to the unknown model type '" + std::string(r.type.substr(0, 64)) + "'";
  inst.id = uint32_t(r.id);
  inst.type = uint32_t(it - names.begin());
  glm::vec3 lo = glm::vec3(bounds.min) - 64.0f, hi = glm::vec3(bounds.max) + 64.0f;
  inst.position = {float(r.v[0]), float(r.v[1]), float(r.v[2])};
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(r.v[k]) || inst.position[k] < lo[k] || inst.position[k] > hi[k])
      return "an instance lies outside the world";
  for (int k = 3; k < 6; ++k)
    if (!std::isfinite(r.v[k]) || std::fabs(r.v[k]) > 1e6) return "an instance has an invalid rotation";
  if (!(r.v[6] > 0.0 && r.v[6] <= 1e4)) return "an instance has an invalid scale";
  inst.rotation = instanceRotation({float(r.v[3]), float(r.v[4]), float(r.v[5])});
  if (r.exact) {
    const double* q = r.q;
    double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::fabs(len - 1.0) < 1e-3)) return "an instance has an invalid rotation";
    inst.rotation = glm::quat(float(q[3]), float(q[0]), float(q[1]), float(q[2]));
  }
  inst.scale = float(r.v[6]);
  inst.seed = uint32_t(uint64_t(r.seed));
  return "";
}

std::string readRow(sqlite3_stmt* q, bool checksums, InstanceRow& r) {
  for (int c = 2; c <= 8; ++c)
    if (sqlite3_column_type(q, c) != SQLITE_FLOAT && sqlite3_column_type(q, c) != SQLITE_INTEGER)
      return "an instance has a non-numeric field";
  r.id = sqlite3_column_int64(q, 0);
  r.seed = sqlite3_column_int64(q, 9);
  r.type = columnText(q, 1);
  for (int k = 0; k < 7; ++k) r.v[k] = sqlite3_column_double(q, 2 + k);
  r.exact = sqlite3_column_type(q, 10) != SQLITE_NULL;
  for (int k = 0; k < 4; ++k) r.q[k] = sqlite3_column_double(q, 10 + k);
  if (checksums &&
      (sqlite3_column_type(q, 14) != SQLITE_INTEGER || sqlite3_column_int64(q, 14) != rowChecksum(r)))
    return "an instance row is damaged (its checksum does not match)";
  return "";
}

}  // namespace

Result<size_t> readObjects(sqlite3* db, bool checksums, Scene& out) {
  if (std::string why = readCatalog(db, out); !why.empty()) return Error{why};
  // Files from before the exact-rotation columns have yaw, pitch and roll only.
  bool exact = queryInt(db, "SELECT 1 FROM pragma_table_info('instances') WHERE name = 'qw'", 0) == 1;
  const char* sql =
      checksums
          ? "SELECT id, type, x, y, z, yaw, pitch, roll, scale, seed, qx, qy, qz, qw, crc FROM instances"
      : exact ? "SELECT id, type, x, y, z, yaw, pitch, roll, scale, seed, qx, qy, qz, qw, NULL FROM instances"
              : "SELECT id, type, x, y, z, yaw, pitch, roll, scale, seed, NULL, NULL, NULL, NULL, NULL "
                "FROM instances";
  Stmt q = prepare(db, sql);
  if (!q) return Error{sqlite3_errmsg(db)};
  std::vector<std::string> names;
  for (const ModelType& t : out.catalog.types()) names.push_back(t.name);
  size_t rows = 0;
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    if (out.instances.size() >= kMaxSceneInstances) return Error{"more than 20 million instances"};
    InstanceRow r;
    Instance inst;
    if (std::string why = readRow(q.get(), checksums, r); !why.empty()) return Error{why};
    if (std::string why = instanceOf(r, names, out.world->bounds(), inst); !why.empty()) return Error{why};
    if (out.instances.find(inst.id)) return Error{"two instances have the same id"};
    out.instances.add(inst);
    ++rows;
  }
  if (rc != SQLITE_DONE) return Error{sqlite3_errmsg(db)};
  out.instances.takeChangedTypes();
  out.instances.clearUnsaved();  // the file holds them all
  return rows;
}

}  // namespace oe::scenefile
