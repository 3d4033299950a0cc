#include "common/lua_configuration.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/string_distance.h"
#include "glog/logging.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/reflection.h"
#include "lua.hpp"

namespace thermal_slam {
namespace common {
namespace {

namespace fs = std::filesystem;
using google::protobuf::Descriptor;
using google::protobuf::EnumValueDescriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

// State of one load, reachable from the `include` function through an upvalue.
struct LoadContext {
  const ConfigurationFileResolver* resolver;
  std::set<std::string> included;  // resolved paths already run
};

enum class IncludeLoad { kLoaded, kAlreadyIncluded, kFailed };

// The C++ part of `include`: kLoaded with the file's chunk pushed, kFailed with
// the error message pushed.
IncludeLoad LoadInclude(lua_State* L, LoadContext* context,
                        const char* basename) {
  const absl::StatusOr<std::string> path = context->resolver->Resolve(basename);
  if (!path.ok()) {
    luaL_where(L, 1);
    lua_pushfstring(L, "include \"%s\": %s", basename,
                    std::string(path.status().message()).c_str());
    lua_concat(L, 2);
    return IncludeLoad::kFailed;
  }
  if (!context->included.insert(*path).second) {
    return IncludeLoad::kAlreadyIncluded;
  }
  const absl::StatusOr<std::string> code = ReadFile(*path);
  if (!code.ok()) {
    luaL_where(L, 1);
    lua_pushstring(L, std::string(code.status().message()).c_str());
    lua_concat(L, 2);
    return IncludeLoad::kFailed;
  }
  return luaL_loadbufferx(L, code->data(), code->size(), ("@" + *path).c_str(),
                          "t") == LUA_OK
             ? IncludeLoad::kLoaded
             : IncludeLoad::kFailed;
}

// Lua: include "name.lua" -- runs the named configuration file once.
// A Lua error longjmps past C++ destructors (the strings and statuses of the
// lookup leaked on every failed include, found by the fuzzer), so errors are
// raised only here, where no C++ object is alive.
int LuaInclude(lua_State* L) {
  auto* context =
      static_cast<LoadContext*>(lua_touserdata(L, lua_upvalueindex(1)));
  const char* basename = luaL_checkstring(L, 1);
  switch (LoadInclude(L, context, basename)) {
    case IncludeLoad::kAlreadyIncluded:
      return 0;
    case IncludeLoad::kFailed:
      return lua_error(L);
    case IncludeLoad::kLoaded:
      break;
  }
  lua_call(L, 0, 0);
  return 0;
}

std::string LuaTypeName(lua_State* L, int index) {
  switch (lua_type(L, index)) {
    case LUA_TNUMBER:
      return lua_isinteger(L, index) ? "an integer" : "a number";
    case LUA_TSTRING:
      return absl::StrCat("a string (\"", lua_tostring(L, index), "\")");
    case LUA_TBOOLEAN:
      return lua_toboolean(L, index) ? "a boolean (true)" : "a boolean (false)";
    case LUA_TTABLE:
      return "a table";
    case LUA_TNIL:
      return "nil";
    default:
      return absl::StrCat("a ", luaL_typename(L, index));
  }
}

std::string ExpectedTypeName(const FieldDescriptor* field) {
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
      return absl::StrCat("an integer (", field->type_name(), ")");
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      return absl::StrCat("a number (", field->type_name(), ")");
    case FieldDescriptor::CPPTYPE_BOOL:
      return "a boolean";
    case FieldDescriptor::CPPTYPE_STRING:
      return "a string";
    case FieldDescriptor::CPPTYPE_ENUM: {
      std::vector<std::string> names;
      for (int i = 0; i < field->enum_type()->value_count(); ++i) {
        names.push_back(field->enum_type()->value(i)->name());
      }
      return absl::StrCat("one of the names ", absl::StrJoin(names, ", "),
                          " (enum ", field->enum_type()->name(), ")");
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return absl::StrCat("a table (", field->message_type()->name(), ")");
  }
  return "?";
}

// A field may be left out of the Lua table when it is repeated or was declared
// with the proto3 `optional` keyword.
bool IsOptionalInLua(const FieldDescriptor* field) {
  return field->is_repeated() || field->has_optional_keyword();
}

// Converts the Lua table at the top of the stack into messages.
class TableConverter {
 public:
  TableConverter(lua_State* L, std::string file)
      : L_(L), file_(std::move(file)) {}

  // Table at stack index -1 into 'message'; 'path' is its key path ("" at the
  // top).
  absl::Status ToMessage(const std::string& path, Message* message) {
    const Descriptor* descriptor = message->GetDescriptor();
    const Reflection* reflection = message->GetReflection();
    std::set<const FieldDescriptor*> given;
    lua_pushnil(L_);
    while (lua_next(L_, -2) != 0) {
      // Stack: table, key, value.
      if (lua_type(L_, -2) != LUA_TSTRING) {
        const std::string key_description = LuaTypeName(L_, -2);
        lua_pop(L_, 2);
        return Error(path, absl::StrCat("has a key that is ", key_description,
                                        "; the table of ", descriptor->name(),
                                        " takes only named keys"));
      }
      const std::string key = lua_tostring(L_, -2);
      const std::string key_path = Join(path, key);
      const FieldDescriptor* field = descriptor->FindFieldByName(key);
      if (field == nullptr) {
        lua_pop(L_, 2);
        return UnknownKeyError(key_path, key, descriptor);
      }
      absl::Status status = field->is_map() ? SetMap(key_path, field, message)
                            : field->is_repeated()
                                ? SetRepeated(key_path, field, message)
                                : SetSingular(key_path, field, message);
      lua_pop(L_, 1);  // value
      if (!status.ok()) {
        lua_pop(L_, 1);  // key
        return status;
      }
      given.insert(field);
    }
    for (int i = 0; i < descriptor->field_count(); ++i) {
      const FieldDescriptor* field = descriptor->field(i);
      if (given.count(field) != 0 || IsOptionalInLua(field)) continue;
      return absl::InvalidArgumentError(
          absl::StrFormat("%s: missing key '%s': expected %s", file_,
                          Join(path, field->name()), ExpectedTypeName(field)));
    }
    (void)reflection;
    return absl::OkStatus();
  }

 private:
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : absl::StrCat(path, ".", key);
  }

  absl::Status Error(const std::string& path, const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: %s %s", file_,
        path.empty() ? "the returned table" : "key '" + path + "'", what));
  }

  absl::Status TypeError(const std::string& path, const FieldDescriptor* field,
                         int index) const {
    return Error(path,
                 absl::StrCat("expects ", ExpectedTypeName(field),
                              " but the value is ", LuaTypeName(L_, index)));
  }

  absl::Status UnknownKeyError(const std::string& key_path,
                               const std::string& key,
                               const Descriptor* descriptor) const {
    std::vector<std::string> names;
    for (int i = 0; i < descriptor->field_count(); ++i) {
      names.push_back(descriptor->field(i)->name());
    }
    std::string message = absl::StrFormat("%s: unknown key '%s' in %s", file_,
                                          key_path, descriptor->full_name());
    const std::string::size_type dot = key_path.rfind('.');
    const std::string prefix =
        dot == std::string::npos ? "" : key_path.substr(0, dot + 1);
    const std::string nearest = NearestString(key, names);
    if (!nearest.empty()) {
      absl::StrAppend(&message, "; did you mean '", prefix, nearest, "'?");
      return absl::InvalidArgumentError(message);
    }
    // Not a typo of a key at this level: perhaps of a key further down.
    std::vector<std::string> nested_paths;
    CollectNestedPaths(descriptor, "", /*depth=*/0, &nested_paths);
    std::vector<std::string> nested_names;
    for (const std::string& path : nested_paths) {
      nested_names.push_back(path.substr(path.rfind('.') + 1));
    }
    const std::string nested = NearestString(key, nested_names);
    if (!nested.empty()) {
      const auto it =
          std::find(nested_names.begin(), nested_names.end(), nested);
      absl::StrAppend(&message, "; did you mean '", prefix,
                      nested_paths[it - nested_names.begin()], "'?");
    } else if (!names.empty()) {
      absl::StrAppend(&message, "; valid keys: ", absl::StrJoin(names, ", "));
    }
    return absl::InvalidArgumentError(message);
  }

  // Paths ("a.b.c") of every field below 'descriptor', sub-messages first level
  // excluded (those are the direct keys), to a bounded depth.
  static void CollectNestedPaths(const Descriptor* descriptor,
                                 const std::string& path, int depth,
                                 std::vector<std::string>* paths) {
    constexpr int kMaxDepth = 8;
    if (depth > kMaxDepth) return;
    for (int i = 0; i < descriptor->field_count(); ++i) {
      const FieldDescriptor* field = descriptor->field(i);
      const std::string field_path = Join(path, field->name());
      if (depth > 0) paths->push_back(field_path);
      if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE &&
          !field->is_map()) {
        CollectNestedPaths(field->message_type(), field_path, depth + 1, paths);
      }
    }
  }

  // Reads an integral Lua number at 'index' (integers, or floats like 2^10 that
  // hold an integral value).
  absl::StatusOr<int64_t> ReadInteger(const std::string& path,
                                      const FieldDescriptor* field, int index) {
    if (lua_type(L_, index) != LUA_TNUMBER)
      return TypeError(path, field, index);
    if (lua_isinteger(L_, index))
      return static_cast<int64_t>(lua_tointeger(L_, index));
    const double value = lua_tonumber(L_, index);
    if (std::floor(value) != value || std::abs(value) > 9.2e18) {
      return Error(path, absl::StrFormat("expects %s but the value is %.17g",
                                         ExpectedTypeName(field), value));
    }
    return static_cast<int64_t>(value);
  }

  absl::Status CheckRange(const std::string& path, const FieldDescriptor* field,
                          int64_t value, int64_t min, int64_t max) const {
    if (value < min || value > max) {
      return Error(path,
                   absl::StrFormat("expects %s in [%d, %d] but the value is %d",
                                   ExpectedTypeName(field), min, max, value));
    }
    return absl::OkStatus();
  }

  // Reads the Lua value at stack index 'index' as one element of 'field' and
  // stores it with 'set' (singular) or 'add' (repeated) semantics.
  absl::Status SetValue(const std::string& path, const FieldDescriptor* field,
                        Message* message, int index, bool add) {
    const Reflection* r = message->GetReflection();
    switch (field->cpp_type()) {
      case FieldDescriptor::CPPTYPE_INT32:
      case FieldDescriptor::CPPTYPE_INT64:
      case FieldDescriptor::CPPTYPE_UINT32:
      case FieldDescriptor::CPPTYPE_UINT64: {
        const absl::StatusOr<int64_t> value = ReadInteger(path, field, index);
        if (!value.ok()) return value.status();
        absl::Status status;
        if (field->cpp_type() == FieldDescriptor::CPPTYPE_INT32) {
          status = CheckRange(path, field, *value,
                              std::numeric_limits<int32_t>::min(),
                              std::numeric_limits<int32_t>::max());
          if (status.ok()) {
            add ? r->AddInt32(message, field, static_cast<int32_t>(*value))
                : r->SetInt32(message, field, static_cast<int32_t>(*value));
          }
        } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_UINT32) {
          status = CheckRange(path, field, *value, 0,
                              std::numeric_limits<uint32_t>::max());
          if (status.ok()) {
            add ? r->AddUInt32(message, field, static_cast<uint32_t>(*value))
                : r->SetUInt32(message, field, static_cast<uint32_t>(*value));
          }
        } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_UINT64) {
          status = CheckRange(path, field, *value, 0,
                              std::numeric_limits<int64_t>::max());
          if (status.ok()) {
            add ? r->AddUInt64(message, field, static_cast<uint64_t>(*value))
                : r->SetUInt64(message, field, static_cast<uint64_t>(*value));
          }
        } else {
          add ? r->AddInt64(message, field, *value)
              : r->SetInt64(message, field, *value);
        }
        return status;
      }
      case FieldDescriptor::CPPTYPE_DOUBLE:
      case FieldDescriptor::CPPTYPE_FLOAT: {
        if (lua_type(L_, index) != LUA_TNUMBER)
          return TypeError(path, field, index);
        const double value = lua_tonumber(L_, index);
        if (field->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
          add ? r->AddDouble(message, field, value)
              : r->SetDouble(message, field, value);
        } else {
          add ? r->AddFloat(message, field, static_cast<float>(value))
              : r->SetFloat(message, field, static_cast<float>(value));
        }
        return absl::OkStatus();
      }
      case FieldDescriptor::CPPTYPE_BOOL: {
        if (lua_type(L_, index) != LUA_TBOOLEAN)
          return TypeError(path, field, index);
        const bool value = lua_toboolean(L_, index) != 0;
        add ? r->AddBool(message, field, value)
            : r->SetBool(message, field, value);
        return absl::OkStatus();
      }
      case FieldDescriptor::CPPTYPE_STRING: {
        if (lua_type(L_, index) != LUA_TSTRING)
          return TypeError(path, field, index);
        size_t length = 0;
        const char* data = lua_tolstring(L_, index, &length);
        std::string value(data, length);
        add ? r->AddString(message, field, std::move(value))
            : r->SetString(message, field, std::move(value));
        return absl::OkStatus();
      }
      case FieldDescriptor::CPPTYPE_ENUM: {
        if (lua_type(L_, index) != LUA_TSTRING)
          return TypeError(path, field, index);
        const std::string name = lua_tostring(L_, index);
        const EnumValueDescriptor* value =
            field->enum_type()->FindValueByName(name);
        if (value == nullptr) {
          std::vector<std::string> names;
          for (int i = 0; i < field->enum_type()->value_count(); ++i) {
            names.push_back(field->enum_type()->value(i)->name());
          }
          std::string what = absl::StrCat("expects ", ExpectedTypeName(field),
                                          " but the value is \"", name, "\"");
          const std::string nearest = NearestString(name, names);
          if (!nearest.empty())
            absl::StrAppend(&what, "; did you mean \"", nearest, "\"?");
          return Error(path, what);
        }
        add ? r->AddEnum(message, field, value)
            : r->SetEnum(message, field, value);
        return absl::OkStatus();
      }
      case FieldDescriptor::CPPTYPE_MESSAGE: {
        if (lua_type(L_, index) != LUA_TTABLE)
          return TypeError(path, field, index);
        Message* sub = add ? r->AddMessage(message, field)
                           : r->MutableMessage(message, field);
        lua_pushvalue(L_, index);
        absl::Status status = ToMessage(path, sub);
        lua_pop(L_, 1);
        return status;
      }
    }
    return Error(path, "has a type ThermalSLAM cannot read");
  }

  absl::Status SetSingular(const std::string& path,
                           const FieldDescriptor* field, Message* message) {
    return SetValue(path, field, message, lua_gettop(L_), /*add=*/false);
  }

  // A Lua array {v1, v2, ...} (keys exactly 1..n) into a repeated field.
  absl::Status SetRepeated(const std::string& path,
                           const FieldDescriptor* field, Message* message) {
    const int table = lua_gettop(L_);
    if (lua_type(L_, table) != LUA_TTABLE) {
      return Error(path,
                   absl::StrCat("expects a list of ", ExpectedTypeName(field),
                                " but the value is ", LuaTypeName(L_, table)));
    }
    const lua_Integer length = static_cast<lua_Integer>(lua_rawlen(L_, table));
    lua_Integer count = 0;
    lua_pushnil(L_);
    while (lua_next(L_, table) != 0) {
      ++count;
      const bool in_sequence = lua_isinteger(L_, -2) &&
                               lua_tointeger(L_, -2) >= 1 &&
                               lua_tointeger(L_, -2) <= length;
      lua_pop(L_, 1);
      if (!in_sequence) {
        lua_pop(L_, 1);
        return Error(
            path, "expects a list {v1, v2, ...} but the table has other keys");
      }
    }
    if (count != length) {
      return Error(path,
                   "expects a list {v1, v2, ...} but the table has holes");
    }
    for (lua_Integer i = 1; i <= length; ++i) {
      lua_rawgeti(L_, table, i);
      absl::Status status = SetValue(absl::StrCat(path, "[", i, "]"), field,
                                     message, lua_gettop(L_), /*add=*/true);
      lua_pop(L_, 1);
      if (!status.ok()) return status;
    }
    return absl::OkStatus();
  }

  // A table {key = value, ...} into a proto map field.
  absl::Status SetMap(const std::string& path, const FieldDescriptor* field,
                      Message* message) {
    const int table = lua_gettop(L_);
    if (lua_type(L_, table) != LUA_TTABLE) return TypeError(path, field, table);
    const FieldDescriptor* key_field = field->message_type()->map_key();
    const FieldDescriptor* value_field = field->message_type()->map_value();
    lua_pushnil(L_);
    while (lua_next(L_, table) != 0) {
      // Stack: ..., table, key, value. Convert the key on a copy so lua_next
      // keeps its original.
      Message* entry = message->GetReflection()->AddMessage(message, field);
      lua_pushvalue(L_, -2);
      const std::string key_text =
          lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : "?";
      absl::Status status =
          SetValue(absl::StrCat(path, "[", key_text, "]"), key_field, entry,
                   lua_gettop(L_), /*add=*/false);
      lua_pop(L_, 1);
      if (status.ok()) {
        status = SetValue(absl::StrCat(path, ".", key_text), value_field, entry,
                          lua_gettop(L_), /*add=*/false);
      }
      lua_pop(L_, 1);
      if (!status.ok()) {
        lua_pop(L_, 1);
        return status;
      }
    }
    return absl::OkStatus();
  }

  lua_State* L_;
  const std::string file_;
};

int TraceBack(lua_State* L) {
  const char* message = lua_tostring(L, 1);
  luaL_traceback(
      L, L, message == nullptr ? "(error object is not a string)" : message, 1);
  return 1;
}

struct LuaStateDeleter {
  void operator()(lua_State* L) const { lua_close(L); }
};

// ---- Printing a message as Lua. ----

std::string LuaQuote(const std::string& text) {
  std::string result = "\"";
  for (const unsigned char c : text) {
    switch (c) {
      case '"':
        result += "\\\"";
        break;
      case '\\':
        result += "\\\\";
        break;
      case '\n':
        result += "\\n";
        break;
      case '\r':
        result += "\\r";
        break;
      case '\t':
        result += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          result += absl::StrFormat("\\%03d", c);
        } else {
          result += static_cast<char>(c);
        }
    }
  }
  return result + "\"";
}

std::string LuaNumber(double value) {
  if (std::isnan(value)) return "(0/0)";
  if (std::isinf(value)) return value > 0 ? "math.huge" : "-math.huge";
  return absl::StrFormat("%.17g", value);
}

bool IsLuaIdentifier(const std::string& name) {
  static const std::set<std::string> kKeywords = {
      "and",      "break",  "do",   "else", "elseif", "end",  "false", "for",
      "function", "goto",   "if",   "in",   "local",  "nil",  "not",   "or",
      "repeat",   "return", "then", "true", "until",  "while"};
  if (name.empty() || kKeywords.count(name) != 0) return false;
  if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  }
  return true;
}

void AppendMessage(const Message& message, int indent, std::string* out);

std::string ValueToLua(const Message& message, const FieldDescriptor* field,
                       int index, int indent) {
  const Reflection* r = message.GetReflection();
  const bool repeated = field->is_repeated();
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return absl::StrCat(repeated ? r->GetRepeatedInt32(message, field, index)
                                   : r->GetInt32(message, field));
    case FieldDescriptor::CPPTYPE_INT64:
      return absl::StrCat(repeated ? r->GetRepeatedInt64(message, field, index)
                                   : r->GetInt64(message, field));
    case FieldDescriptor::CPPTYPE_UINT32:
      return absl::StrCat(repeated ? r->GetRepeatedUInt32(message, field, index)
                                   : r->GetUInt32(message, field));
    case FieldDescriptor::CPPTYPE_UINT64:
      return absl::StrCat(repeated ? r->GetRepeatedUInt64(message, field, index)
                                   : r->GetUInt64(message, field));
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return LuaNumber(repeated ? r->GetRepeatedDouble(message, field, index)
                                : r->GetDouble(message, field));
    case FieldDescriptor::CPPTYPE_FLOAT: {
      const float value = repeated ? r->GetRepeatedFloat(message, field, index)
                                   : r->GetFloat(message, field);
      if (std::isnan(value) || std::isinf(value)) return LuaNumber(value);
      return absl::StrFormat("%.9g", value);
    }
    case FieldDescriptor::CPPTYPE_BOOL:
      return (repeated ? r->GetRepeatedBool(message, field, index)
                       : r->GetBool(message, field))
                 ? "true"
                 : "false";
    case FieldDescriptor::CPPTYPE_STRING:
      return LuaQuote(repeated ? r->GetRepeatedString(message, field, index)
                               : r->GetString(message, field));
    case FieldDescriptor::CPPTYPE_ENUM:
      return LuaQuote((repeated ? r->GetRepeatedEnum(message, field, index)
                                : r->GetEnum(message, field))
                          ->name());
    case FieldDescriptor::CPPTYPE_MESSAGE: {
      std::string out;
      AppendMessage(repeated ? r->GetRepeatedMessage(message, field, index)
                             : r->GetMessage(message, field),
                    indent, &out);
      return out;
    }
  }
  return "nil";
}

void AppendMessage(const Message& message, int indent, std::string* out) {
  const Descriptor* descriptor = message.GetDescriptor();
  const Reflection* r = message.GetReflection();
  const std::string pad(2 * (indent + 1), ' ');
  *out += "{\n";
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    if (field->has_presence() && !r->HasField(message, field)) continue;
    const std::string key = IsLuaIdentifier(field->name())
                                ? field->name()
                                : "[" + LuaQuote(field->name()) + "]";
    if (field->is_map()) {
      *out += pad + key + " = {\n";
      const FieldDescriptor* key_field = field->message_type()->map_key();
      const FieldDescriptor* value_field = field->message_type()->map_value();
      for (int j = 0; j < r->FieldSize(message, field); ++j) {
        const Message& entry = r->GetRepeatedMessage(message, field, j);
        *out += pad + "  [" + ValueToLua(entry, key_field, 0, indent + 2) +
                "] = " + ValueToLua(entry, value_field, 0, indent + 2) + ",\n";
      }
      *out += pad + "},\n";
    } else if (field->is_repeated()) {
      *out += pad + key + " = {";
      const int size = r->FieldSize(message, field);
      const bool multiline =
          field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
      for (int j = 0; j < size; ++j) {
        if (multiline) {
          *out += "\n" + pad + "  " +
                  ValueToLua(message, field, j, indent + 2) + ",";
        } else {
          *out +=
              (j == 0 ? " " : ", ") + ValueToLua(message, field, j, indent + 1);
        }
      }
      *out += multiline && size > 0 ? "\n" + pad + "},\n"
                                    : (size > 0 ? " },\n" : "},\n");
    } else {
      *out += pad + key + " = " + ValueToLua(message, field, -1, indent + 1) +
              ",\n";
    }
  }
  *out += std::string(2 * indent, ' ') + "}";
}

}  // namespace

ConfigurationFileResolver::ConfigurationFileResolver(
    std::vector<std::string> directories)
    : directories_(std::move(directories)) {}

absl::StatusOr<std::string> ConfigurationFileResolver::Resolve(
    const std::string& basename) const {
  std::vector<std::string> tried;
  if (fs::path(basename).is_absolute()) {
    if (fs::is_regular_file(basename)) return basename;
    tried.push_back(basename);
  } else {
    for (const std::string& directory : directories_) {
      const fs::path candidate = fs::path(directory) / basename;
      if (fs::is_regular_file(candidate))
        return candidate.lexically_normal().string();
      tried.push_back(candidate.lexically_normal().string());
    }
  }
  return absl::NotFoundError(
      absl::StrCat("configuration file '", basename,
                   "' not found; tried: ", absl::StrJoin(tried, ", ")));
}

std::string ShippedConfigurationDirectory() {
  // An installed program lives in PREFIX/bin with the files in
  // PREFIX/share/thermal_slam/configuration_files.
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() /
                               "share/thermal_slam/configuration_files";
    if (fs::is_directory(installed, error)) return installed.string();
  }
#ifdef THERMAL_SLAM_SOURCE_DIR
  return std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";
#else
  return "configuration_files";
#endif
}

ConfigurationFileResolver MakeConfigurationFileResolver(
    const std::string& user_directory) {
  std::vector<std::string> directories;
  if (!user_directory.empty()) directories.push_back(user_directory);
  directories.push_back(ShippedConfigurationDirectory());
  return ConfigurationFileResolver(std::move(directories));
}

absl::Status LoadLuaConfigurationFromString(
    const ConfigurationFileResolver& resolver, const std::string& code,
    const std::string& chunk_name, google::protobuf::Message* message) {
  std::unique_ptr<lua_State, LuaStateDeleter> state(luaL_newstate());
  lua_State* L = state.get();
  luaL_openlibs(L);
  LoadContext context{&resolver, {chunk_name}};
  lua_pushlightuserdata(L, &context);
  lua_pushcclosure(L, &LuaInclude, 1);
  lua_setglobal(L, "include");

  lua_pushcfunction(L, &TraceBack);
  const int handler = lua_gettop(L);
  if (luaL_loadbufferx(L, code.data(), code.size(), ("@" + chunk_name).c_str(),
                       "t") != LUA_OK ||
      lua_pcall(L, 0, 1, handler) != LUA_OK) {
    return absl::InvalidArgumentError(
        absl::StrCat("error in Lua configuration: ", lua_tostring(L, -1)));
  }
  if (lua_type(L, -1) != LUA_TTABLE) {
    return absl::InvalidArgumentError(absl::StrCat(
        chunk_name, ": the file must end with `return options` (a table of ",
        message->GetDescriptor()->name(), ") but returns ",
        LuaTypeName(L, -1)));
  }
  message->Clear();
  return TableConverter(L, chunk_name).ToMessage("", message);
}

absl::Status LoadLuaConfiguration(const ConfigurationFileResolver& resolver,
                                  const std::string& basename,
                                  google::protobuf::Message* message) {
  const absl::StatusOr<std::string> path = resolver.Resolve(basename);
  if (!path.ok()) return path.status();
  const absl::StatusOr<std::string> code = ReadFile(*path);
  if (!code.ok()) return code.status();
  return LoadLuaConfigurationFromString(resolver, *code, *path, message);
}

std::string ToLuaConfiguration(const google::protobuf::Message& message) {
  std::string out =
      "-- " + message.GetDescriptor()->full_name() + "\noptions = ";
  AppendMessage(message, 0, &out);
  out += "\n\nreturn options\n";
  return out;
}

}  // namespace common
}  // namespace thermal_slam
