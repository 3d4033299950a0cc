#include "scripts/configuration_doc/configuration_doc.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "google/protobuf/descriptor.pb.h"
#include "google/protobuf/dynamic_message.h"
#include "google/protobuf/text_format.h"

namespace thermal_slam {
namespace configuration_doc {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::DescriptorPool;
using google::protobuf::EnumDescriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;
using google::protobuf::SourceLocation;

class CollectingErrors : public DescriptorPool::ErrorCollector {
 public:
  void AddError(const std::string& filename, const std::string& element_name,
                const Message* /*descriptor*/, ErrorLocation /*location*/,
                const std::string& message) override {
    errors_.push_back(
        absl::StrCat(filename, ": ", element_name, ": ", message));
  }
  std::string Joined() const { return absl::StrJoin(errors_, "; "); }

 private:
  std::vector<std::string> errors_;
};

// The paragraphs of a comment, each on one line.
std::vector<std::string> Paragraphs(const std::string& comment) {
  std::vector<std::string> paragraphs;
  std::string current;
  for (absl::string_view line : absl::StrSplit(comment, '\n')) {
    line = absl::StripAsciiWhitespace(line);
    if (line.empty()) {
      if (!current.empty()) paragraphs.push_back(current);
      current.clear();
      continue;
    }
    if (!current.empty()) current += ' ';
    absl::StrAppend(&current, line);
  }
  if (!current.empty()) paragraphs.push_back(current);
  return paragraphs;
}

// The leading and then the trailing comment of 'descriptor', as paragraphs.
template <typename D>
std::vector<std::string> CommentParagraphs(const D& descriptor) {
  SourceLocation location;
  if (!descriptor.GetSourceLocation(&location)) return {};
  std::vector<std::string> paragraphs = Paragraphs(location.leading_comments);
  for (std::string& paragraph : Paragraphs(location.trailing_comments)) {
    paragraphs.push_back(std::move(paragraph));
  }
  return paragraphs;
}

// Text for a Markdown table cell: one line, '|' escaped.
std::string TableCell(absl::string_view text) {
  return absl::StrReplaceAll(text, {{"|", "\\|"}, {"\n", " "}});
}

std::string Code(absl::string_view text) {
  return absl::StrCat("`", text, "`");
}

// "thermal_slam.proto.Outer.Inner" -> "Outer.Inner".
std::string RelativeName(const std::string& full_name,
                         const std::string& package) {
  if (!package.empty() && absl::StartsWith(full_name, package + ".")) {
    return full_name.substr(package.size() + 1);
  }
  return full_name;
}

// GitHub's anchor of a heading: lower case, only letters, digits, '-', '_'.
std::string Anchor(absl::string_view heading) {
  std::string anchor;
  for (const char c : heading) {
    if (absl::ascii_isalnum(c) || c == '-' || c == '_') {
      anchor += absl::ascii_tolower(c);
    } else if (c == ' ') {
      anchor += '-';
    }
  }
  return anchor;
}

std::string MessageName(const Descriptor& message) {
  return RelativeName(message.full_name(), message.file()->package());
}

std::string EnumName(const EnumDescriptor& enumeration) {
  return RelativeName(enumeration.full_name(), enumeration.file()->package());
}

std::string MessageLink(const Descriptor& message) {
  const std::string name = MessageName(message);
  return absl::StrCat("[", name, "](#", Anchor(name), ")");
}

// One place a message is used: its Lua key and, when the root has defaults,
// the default value there.
struct Occurrence {
  const Root* root;
  std::string key;          // below the root: "sensors.laser"
  const Message* defaults;  // nullptr: none (a list element, an unset field)
};

std::string FullKey(const Occurrence& occurrence) {
  return occurrence.key.empty()
             ? occurrence.root->lua_variable
             : absl::StrCat(occurrence.root->lua_variable, ".", occurrence.key);
}

std::string ChildKey(const std::string& key, const FieldDescriptor& field) {
  return key.empty() ? field.name() : absl::StrCat(key, ".", field.name());
}

// The messages reached from the roots, in depth-first order of their fields,
// with every place each is used.
class MessageWalk {
 public:
  void Visit(const Descriptor& message, const Root& root,
             const std::string& key, const Message* defaults) {
    auto [it, inserted] = occurrences_.try_emplace(&message);
    if (inserted) order_.push_back(&message);
    it->second.push_back(Occurrence{&root, key, defaults});
    if (std::find(stack_.begin(), stack_.end(), &message) != stack_.end()) {
      return;  // a recursive message: its fields are listed once
    }
    stack_.push_back(&message);
    for (int i = 0; i < message.field_count(); ++i) {
      const FieldDescriptor& field = *message.field(i);
      if (field.cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) continue;
      const std::string child_key = ChildKey(key, field);
      if (field.is_map()) {
        const FieldDescriptor& value = *field.message_type()->map_value();
        if (value.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
          Visit(*value.message_type(), root, child_key + "[KEY]", nullptr);
        }
      } else if (field.is_repeated()) {
        Visit(*field.message_type(), root, child_key + "[i]", nullptr);
      } else {
        const Message* child = nullptr;
        if (defaults != nullptr &&
            defaults->GetReflection()->HasField(*defaults, &field)) {
          child = &defaults->GetReflection()->GetMessage(*defaults, &field);
        }
        Visit(*field.message_type(), root, child_key, child);
      }
    }
    stack_.pop_back();
  }

  const std::vector<const Descriptor*>& order() const { return order_; }
  const std::vector<Occurrence>& occurrences(const Descriptor& message) const {
    return occurrences_.at(&message);
  }
  bool Reached(const Descriptor& message) const {
    return occurrences_.contains(&message);
  }

 private:
  std::vector<const Descriptor*> order_;
  absl::flat_hash_map<const Descriptor*, std::vector<Occurrence>> occurrences_;
  std::vector<const Descriptor*> stack_;
};

std::string ScalarValue(const Message& message, const FieldDescriptor& field,
                        int index) {
  google::protobuf::TextFormat::Printer printer;
  printer.SetSingleLineMode(true);
  std::string text;
  printer.PrintFieldValueToString(message, &field, index, &text);
  return text;
}

// The default of 'field' in 'message' as Markdown, or "" for a message field
// (its own section has its fields' defaults).
std::string DefaultValue(const Message& message, const FieldDescriptor& field) {
  const Reflection& reflection = *message.GetReflection();
  if (field.is_map()) {
    const FieldDescriptor& key = *field.message_type()->map_key();
    const FieldDescriptor& value = *field.message_type()->map_value();
    std::vector<std::string> entries;
    for (int i = 0; i < reflection.FieldSize(message, &field); ++i) {
      const Message& entry = reflection.GetRepeatedMessage(message, &field, i);
      entries.push_back(
          absl::StrCat("[", ScalarValue(entry, key, -1), "] = ",
                       value.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE
                           ? "{...}"
                           : ScalarValue(entry, value, -1)));
    }
    return Code(absl::StrCat("{", absl::StrJoin(entries, ", "), "}"));
  }
  if (field.is_repeated()) {
    const int size = reflection.FieldSize(message, &field);
    if (field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      return size == 0 ? Code("{}")
                       : absl::StrCat(size, size == 1 ? " entry" : " entries");
    }
    std::vector<std::string> values;
    for (int i = 0; i < size; ++i) {
      values.push_back(ScalarValue(message, field, i));
    }
    return Code(absl::StrCat("{", absl::StrJoin(values, ", "), "}"));
  }
  if (field.has_optional_keyword() && !reflection.HasField(message, &field)) {
    return "unset";
  }
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
    return field.has_optional_keyword() ? "set" : "";
  }
  return Code(ScalarValue(message, field, -1));
}

// The default column of 'field': one value if every place agrees, else each
// place's value.
std::string DefaultCell(const FieldDescriptor& field,
                        const std::vector<Occurrence>& occurrences) {
  // The message's key (not the field's: the row names the field), value.
  std::vector<std::pair<std::string, std::string>> values;
  bool every_place_has_one = true;
  for (const Occurrence& occurrence : occurrences) {
    if (occurrence.defaults == nullptr) {
      every_place_has_one = false;
      continue;
    }
    const std::string key = ChildKey(occurrence.key, field);
    const std::vector<std::string>& unset =
        occurrence.root->keys_without_default;
    std::string value =
        std::find(unset.begin(), unset.end(), key) != unset.end()
            ? "none: every file sets it"
            : DefaultValue(*occurrence.defaults, field);
    if (value.empty()) continue;
    values.emplace_back(FullKey(occurrence), value);
  }
  std::set<std::string> distinct;
  for (const auto& [key, value] : values) distinct.insert(value);
  if (distinct.empty()) return "";
  if (distinct.size() == 1 && every_place_has_one) return *distinct.begin();
  std::vector<std::string> lines;
  for (const auto& [key, value] : values) {
    lines.push_back(absl::StrCat(Code(key), ": ", value));
  }
  return absl::StrJoin(lines, "<br>");
}

std::string TypeCell(const FieldDescriptor& field) {
  if (field.is_map()) {
    const FieldDescriptor& key = *field.message_type()->map_key();
    const FieldDescriptor& value = *field.message_type()->map_value();
    if (value.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      return absl::StrCat("map of ", key.type_name(), " to ",
                          MessageLink(*value.message_type()));
    }
    return Code(
        absl::StrCat("map<", key.type_name(), ", ", value.type_name(), ">"));
  }
  std::string type;
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
    type = MessageLink(*field.message_type());
  } else if (field.cpp_type() == FieldDescriptor::CPPTYPE_ENUM) {
    type = absl::StrCat("enum ", Code(EnumName(*field.enum_type())));
  } else {
    type = field.type_name();
  }
  if (field.is_repeated()) return absl::StrCat("repeated ", type);
  if (field.has_optional_keyword()) return absl::StrCat("optional ", type);
  return type;
}

int StartLine(const FieldDescriptor& field) {
  SourceLocation location;
  return field.GetSourceLocation(&location) ? location.start_line : -1;
}

int EndLine(const FieldDescriptor& field) {
  SourceLocation location;
  return field.GetSourceLocation(&location) ? location.end_line : -1;
}

// The description of the field 'index' of 'message': its comment or, for an
// uncommented field declared on the line after a field of the same type under
// a leading comment ("min_range" and "max_range" under one comment), which
// comment it stands under.
std::string DescriptionCell(const Descriptor& message, int index) {
  const FieldDescriptor& field = *message.field(index);
  const std::vector<std::string> paragraphs = CommentParagraphs(field);
  if (!paragraphs.empty()) return TableCell(absl::StrJoin(paragraphs, " "));
  int head = index;
  while (head > 0 && CommentParagraphs(*message.field(head)).empty()) {
    const FieldDescriptor& previous = *message.field(head - 1);
    const int previous_end = EndLine(previous);
    if (previous_end < 0 ||
        previous_end + 1 != StartLine(*message.field(head)) ||
        previous.type() != field.type() ||
        previous.message_type() != field.message_type() ||
        previous.enum_type() != field.enum_type() ||
        previous.is_repeated() != field.is_repeated()) {
      return "";
    }
    --head;
  }
  // A same-line comment belongs to its own field, not to a group.
  SourceLocation location;
  if (head == index || !message.field(head)->GetSourceLocation(&location) ||
      Paragraphs(location.leading_comments).empty()) {
    return "";
  }
  return absl::StrCat("No comment of its own; declared under ",
                      Code(message.field(head)->name()), "'s.");
}

void AppendEnum(const EnumDescriptor& enumeration, std::string* out) {
  std::string text = Code(EnumName(enumeration));
  const std::vector<std::string> comment = CommentParagraphs(enumeration);
  if (comment.empty()) {
    absl::StrAppend(&text, " is one of:");
  } else {
    absl::StrAppend(&text, ": ", absl::StrJoin(comment, " "));
    if (!absl::EndsWith(text, ":")) absl::StrAppend(&text, " One of:");
  }
  absl::StrAppend(out, "\n", text, "\n\n");
  for (int i = 0; i < enumeration.value_count(); ++i) {
    const auto& value = *enumeration.value(i);
    absl::StrAppend(out, "- ", Code(value.name()));
    const std::vector<std::string> paragraphs = CommentParagraphs(value);
    if (!paragraphs.empty()) {
      absl::StrAppend(out, ": ", absl::StrJoin(paragraphs, " "));
    }
    absl::StrAppend(out, "\n");
  }
}

void AppendSection(const Descriptor& message,
                   const std::vector<Occurrence>& occurrences,
                   std::string* out) {
  absl::StrAppend(out, "### ", MessageName(message), "\n\n");
  for (const std::string& paragraph : CommentParagraphs(message)) {
    absl::StrAppend(out, paragraph, "\n\n");
  }
  std::vector<std::string> keys;
  for (const Occurrence& occurrence : occurrences) {
    keys.push_back(Code(FullKey(occurrence)));
  }
  absl::StrAppend(out, "In ", Code(message.file()->name()), ". ");
  if (keys.empty()) {
    absl::StrAppend(out, "No root reaches it.\n\n");
  } else {
    absl::StrAppend(out, keys.size() == 1 ? "Lua key: " : "Lua keys: ",
                    absl::StrJoin(keys, ", "), ".\n\n");
  }
  if (message.field_count() == 0) {
    absl::StrAppend(out, "No fields.\n");
    return;
  }
  absl::StrAppend(out,
                  "| field | type | default | description |\n"
                  "|---|---|---|---|\n");
  std::vector<const EnumDescriptor*> enums;
  for (int i = 0; i < message.field_count(); ++i) {
    const FieldDescriptor& field = *message.field(i);
    absl::StrAppend(out, "| ", Code(field.name()), " | ", TypeCell(field),
                    " | ", TableCell(DefaultCell(field, occurrences)), " | ",
                    DescriptionCell(message, i), " |\n");
    if (field.cpp_type() == FieldDescriptor::CPPTYPE_ENUM &&
        std::find(enums.begin(), enums.end(), field.enum_type()) ==
            enums.end()) {
      enums.push_back(field.enum_type());
    }
  }
  for (const EnumDescriptor* enumeration : enums) {
    AppendEnum(*enumeration, out);
  }
}

}  // namespace

absl::StatusOr<DescriptorSet> LoadDescriptorSet(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    return absl::NotFoundError(
        absl::StrCat(path, ": cannot open the descriptor set"));
  }
  std::stringstream bytes;
  bytes << stream.rdbuf();
  google::protobuf::FileDescriptorSet set;
  if (!set.ParseFromString(bytes.str())) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": not a FileDescriptorSet"));
  }
  DescriptorSet result;
  result.pool = std::make_unique<DescriptorPool>();
  for (const google::protobuf::FileDescriptorProto& file : set.file()) {
    if (!file.has_source_code_info()) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": ", file.name(),
          " has no source locations (protoc needs --include_source_info)"));
    }
    CollectingErrors errors;
    if (result.pool->BuildFileCollectingErrors(file, &errors) == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": ", errors.Joined()));
    }
    result.files.push_back(file.name());
  }
  return result;
}

absl::StatusOr<std::string> GenerateConfigurationDoc(
    const DescriptorPool& pool, const Spec& spec,
    const common::ConfigurationFileResolver& resolver) {
  google::protobuf::DynamicMessageFactory factory(&pool);
  std::vector<std::unique_ptr<Message>> defaults;
  MessageWalk walk;
  std::vector<size_t> first_of_root;  // index into walk.order()
  for (const Root& root : spec.roots) {
    const Descriptor* message = pool.FindMessageTypeByName(root.message);
    if (message == nullptr) {
      return absl::NotFoundError(absl::StrCat(
          "root ", root.message, ": no such message in the descriptor set"));
    }
    const Message* root_defaults = nullptr;
    if (!root.defaults_code.empty()) {
      defaults.emplace_back(factory.GetPrototype(message)->New());
      const absl::Status status = common::LoadLuaConfigurationFromString(
          resolver, root.defaults_code,
          absl::StrCat("defaults of ", root.message), defaults.back().get());
      if (!status.ok()) return status;
      root_defaults = defaults.back().get();
    }
    first_of_root.push_back(walk.order().size());
    walk.Visit(*message, root, "", root_defaults);
  }
  first_of_root.push_back(walk.order().size());

  std::vector<const Descriptor*> unreached;
  for (const std::string& file_name : spec.option_files) {
    const google::protobuf::FileDescriptor* file =
        pool.FindFileByName(file_name);
    if (file == nullptr) {
      return absl::NotFoundError(
          absl::StrCat(file_name, ": not in the descriptor set"));
    }
    std::vector<const Descriptor*> pending;
    for (int i = 0; i < file->message_type_count(); ++i) {
      pending.push_back(file->message_type(i));
    }
    while (!pending.empty()) {
      const Descriptor* message = pending.front();
      pending.erase(pending.begin());
      if (message->options().map_entry()) continue;
      if (!walk.Reached(*message)) unreached.push_back(message);
      for (int i = 0; i < message->nested_type_count(); ++i) {
        pending.push_back(message->nested_type(i));
      }
    }
  }

  std::vector<const Descriptor*> sections = walk.order();
  sections.insert(sections.end(), unreached.begin(), unreached.end());
  std::set<std::string> anchors;
  for (const Descriptor* message : sections) {
    if (!anchors.insert(Anchor(MessageName(*message))).second) {
      return absl::InvalidArgumentError(absl::StrCat(
          MessageName(*message), ": two messages share this section name"));
    }
  }

  std::string out = spec.preamble;
  for (size_t r = 0; r < spec.roots.size(); ++r) {
    const Root& root = spec.roots[r];
    const Descriptor& message = *pool.FindMessageTypeByName(root.message);
    absl::StrAppend(&out, "\n## ", MessageName(message), ": ",
                    root.lua_variable, "\n\n", root.description, "\n\n");
    if (!root.defaults_description.empty()) {
      absl::StrAppend(&out, root.defaults_description, "\n\n");
    }
    std::vector<std::string> links;
    for (size_t i = first_of_root[r]; i < first_of_root[r + 1]; ++i) {
      links.push_back(MessageLink(*walk.order()[i]));
    }
    absl::StrAppend(&out, "Messages: ", absl::StrJoin(links, ", "), ".\n");
    for (size_t i = first_of_root[r]; i < first_of_root[r + 1]; ++i) {
      absl::StrAppend(&out, "\n");
      AppendSection(*walk.order()[i], walk.occurrences(*walk.order()[i]), &out);
    }
  }
  if (!unreached.empty()) {
    absl::StrAppend(&out,
                    "\n## Messages no root reaches\n\n"
                    "Declared in an options file but reached from no root: "
                    "no Lua file the program loads sets them (a host may "
                    "fill them in C++).\n");
    for (const Descriptor* message : unreached) {
      absl::StrAppend(&out, "\n");
      AppendSection(*message, {}, &out);
    }
  }
  return out;
}

Spec ThermalSlamSpec(const std::vector<std::string>& files) {
  Spec spec;
  spec.preamble = absl::StrCat(
      "# Configuration reference\n"
      "\n"
      "<!-- Generated by scripts/configuration_doc from the comments in "
      "proto/*.proto and the shipped Lua defaults: do not edit. -->\n"
      "\n"
      "Generated from the comments in `proto/*.proto` and the defaults in "
      "`configuration_files/`; do not edit it by hand. After changing a "
      "`.proto` or a shipped default, run `",
      kRegenerateCommand,
      "` from the repository's top folder (after `scripts/build.sh`; with "
      "Bazel: `",
      kBazelRegenerateCommand,
      "`). The test `ConfigurationDoc.CommittedFileIsCurrent` fails while "
      "this file is stale.\n"
      "\n"
      "Every option is a field of a protobuf message. A Lua file returns a "
      "table that is converted into one of the root messages below by "
      "reflection: nested tables are messages, Lua lists repeated fields, "
      "enums are given by name. Loading is strict: every field must be given "
      "except `repeated` fields, maps and fields marked `optional`, and an "
      "unknown key is an error. The `.proto` files are proto3 and declare no "
      "defaults: the *default* column is the value the shipped Lua defaults "
      "give that key (what `thermal_slam config` prints for a file that "
      "changes nothing). Where a message is used under several keys with "
      "different defaults, each key's value is listed. Lengths are in "
      "metres, angles in radians, times in seconds and temperatures in "
      "degrees Celsius unless a name or comment says otherwise.\n");

  Root robot;
  robot.message = "thermal_slam.proto.ThermalSlamOptions";
  robot.lua_variable = "options";
  robot.description =
      "A robot file (`thermal_slam run`, `thermal_slam config`, "
      "`MapBuilder::Create`): `--configuration_basename=ROBOT.lua`, found in "
      "`--configuration_directory` and then in the shipped "
      "`configuration_files/`.";
  robot.defaults_code =
      "include \"sensors.lua\"\n"
      "include \"sources.lua\"\n"
      "include \"trajectory_builder_2d.lua\"\n"
      "include \"pose_graph.lua\"\n"
      "include \"thermal.lua\"\n"
      "include \"map_output.lua\"\n"
      "return {\n"
      "  robot_name = \"\",\n"
      "  sensors = SENSORS,\n"
      "  source = SOURCE,\n"
      "  trajectory_builder = TRAJECTORY_BUILDER_2D,\n"
      "  pose_graph = POSE_GRAPH,\n"
      "  thermal = THERMAL,\n"
      "  map_output = MAP_OUTPUT,\n"
      "}\n";
  robot.defaults_description =
      "Defaults: a robot file that includes `sensors.lua`, `sources.lua`, "
      "`trajectory_builder_2d.lua` (which includes `mapping_2d.lua`), "
      "`pose_graph.lua`, `thermal.lua` and `map_output.lua`, builds `options` "
      "from their tables as the shipped robot files do and overrides "
      "nothing. Check your own file's values with `thermal_slam config "
      "--configuration_basename=ROBOT.lua`.";
  robot.keys_without_default = {"robot_name"};
  spec.roots.push_back(robot);

  Root monitor;
  monitor.message = "thermal_slam.proto.MonitorOptions";
  monitor.lua_variable = "monitor";
  monitor.description =
      "The curing monitor (`thermal_slam monitor add|status|report`, "
      "`--configuration_basename`, default `monitor.lua`).";
  monitor.defaults_code = "include \"monitor.lua\"\nreturn MONITOR\n";
  monitor.defaults_description =
      "Defaults: `monitor.lua` (which includes `curing.lua`).";
  spec.roots.push_back(monitor);

  Root scenario;
  scenario.message = "thermal_slam.proto.SimulationOptions";
  scenario.lua_variable = "scenario";
  scenario.description =
      "A simulated site (`thermal_slam simulate --scenario=NAME`: "
      "`configuration_files/scenarios/NAME.lua`, or a path).";
  scenario.defaults_code =
      "include \"scenarios/scenario_defaults.lua\"\nreturn SCENARIO\n";
  scenario.defaults_description =
      "Defaults: `scenarios/scenario_defaults.lua` (its `SCENARIO` table; "
      "list elements such as walls get theirs from its helper functions, "
      "`WALL`, `DOOR`, ...).";
  spec.roots.push_back(scenario);

  for (const std::string& file : files) {
    if (absl::EndsWith(file, "_options.proto") &&
        !absl::StrContains(file, "testing/")) {
      spec.option_files.push_back(file);
    }
  }
  return spec;
}

}  // namespace configuration_doc
}  // namespace thermal_slam
