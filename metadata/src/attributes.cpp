#include "csef/metadata/attributes.hpp"

#include <ctime>

#include "csef/fields/subject.hpp"
#include "csef/metadata/attribute_names.hpp"

namespace csef::metadata {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void append_provenance(std::vector<formats::Attribute>& a, const baker::BakeJob& c) {
  a.push_back({kTool, std::string("csef")});
  a.push_back({kToolVersionName, std::string(kToolVersion)});
  a.push_back({kCreatedUtc, utc_now()});
  a.push_back({kConfigFile, c.path});
  a.push_back({kConfigText, c.text});
}

void append_parameters(std::vector<formats::Attribute>& a,
                       const fields::ModelParameters& parameters) {
  for (const fields::ModelParameter& p : parameters)
    a.push_back(
        {p.name, std::visit([](const auto& v) { return formats::AttributeValue(v); }, p.value)});
}

void append_model(std::vector<formats::Attribute>& a, const baker::BakeJob& c,
                  const fields::ArmModel& model) {
  if (fields::model_entry(model).sized_by_subject) a.push_back({kSubjectHeight, c.subject.height});
  append_parameters(a, fields::parameters(model));
}

Result<std::vector<double>> numbers_attribute(const formats::FieldFile& file,
                                              const std::string& name) {
  const formats::Attribute* a = file.find_attribute(name);
  if (!a) return make_error("attribute '" + name + "' is missing");
  if (const auto* v = std::get_if<std::vector<double>>(&a->value)) return *v;
  if (const auto* v = std::get_if<double>(&a->value)) return std::vector<double>{*v};
  if (const auto* v = std::get_if<std::int64_t>(&a->value))
    return std::vector<double>{static_cast<double>(*v)};
  return make_error("attribute '" + name + "' is not numeric");
}

Result<std::string> string_attribute(const formats::FieldFile& file, const std::string& name) {
  const formats::Attribute* a = file.find_attribute(name);
  if (!a) return make_error("attribute '" + name + "' is missing");
  if (const auto* v = std::get_if<std::string>(&a->value)) return *v;
  return make_error("attribute '" + name + "' is not a string");
}

fields::ModelParameters model_parameters_from_file(const formats::FieldFile& file) {
  fields::ModelParameters p;
  for (const formats::Attribute& a : file.attributes) {
    if (const auto* v = std::get_if<std::string>(&a.value))
      p.push_back({a.name, *v});
    else if (const auto* d = std::get_if<double>(&a.value))
      p.push_back({a.name, *d});
    else if (const auto* i = std::get_if<std::int64_t>(&a.value))
      p.push_back({a.name, static_cast<double>(*i)});
    else if (const auto* n = std::get_if<std::vector<double>>(&a.value))
      p.push_back({a.name, *n});
  }
  return p;
}

Result<fields::ArmModel> arm_from_file(const formats::FieldFile& file) {
  Result<std::string> name = string_attribute(file, kModel);
  if (!name) return make_error(name.error());
  const fields::ModelEntry* entry = fields::find_model(name.value());
  if (!entry)
    return make_error("attribute 'model' = '" + name.value() + "' is not " + fields::model_names());
  Result<std::vector<double>> lo = numbers_attribute(file, kJointLower);
  Result<std::vector<double>> hi = numbers_attribute(file, kJointUpper);
  for (const std::string* e : {&lo.error(), &hi.error()})
    if (!e->empty()) return make_error(*e);
  if (lo->size() > static_cast<std::size_t>(fields::kMaxDof) || lo->size() != hi->size())
    return make_error("joint limits need " + std::to_string(entry->dof) + " entries");
  // A joint-space file records a model's kinematics only when the subject sizes them
  // (csef_file.cpp); a model with fixed kinematics is then the registry's own, built from a
  // subject carrying the file's joint limits. Every other file records the parameters.
  if (file.kind == "csef" && !entry->sized_by_subject) {
    fields::Subject subject;
    subject.lower = fields::to_joint_vector(*lo);
    subject.upper = fields::to_joint_vector(*hi);
    return entry->from_subject(subject);
  }
  return entry->from_parameters(model_parameters_from_file(file), fields::to_joint_vector(*lo),
                                fields::to_joint_vector(*hi));
}

}  // namespace csef::metadata
