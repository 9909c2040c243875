#include "evaluator/episode/genome_settings.hpp"

#include <stdexcept>

#include "evaluator/episode/settings_json.hpp"

namespace eros::evaluator {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// {"walking": {"knee_gain": value}} for "walking.knee_gain".
nlohmann::json override_of(const std::string& path, double value) {
  nlohmann::json j = value;
  const std::vector<std::string> parts = split_path(path);
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) j = nlohmann::json{{*it, std::move(j)}};
  return j;
}

void set_path(EpisodeSettings& settings, const std::string& path, double value) {
  apply_overrides(settings, override_of(path, value));
}

}  // namespace

std::string validate_extra_genes(const EpisodeSettings& s) {
  if (s.genes.extra.empty()) return {};
  const std::vector<SettingsEntry> entries = settings_list(s);
  for (std::size_t i = 0; i < s.genes.extra.size(); ++i) {
    const ExtraGene& gene = s.genes.extra[i];
    const std::string where = "genes.extra[" + std::to_string(i) + "] ('" + gene.path + "')";
    const SettingsEntry* entry = nullptr;
    for (const SettingsEntry& e : entries)
      if (e.path == gene.path) entry = &e;
    if (entry == nullptr) return where + ": no such episode setting (docs/settings.md lists them)";
    if (entry->kind != "number") return where + ": a gene must be a number setting, this one is " + entry->kind;
    if (gene.path.rfind("genes.", 0) == 0) return where + ": the gene ranges cannot be genes";
    for (const double end : {gene.min, gene.max}) {
      EpisodeSettings at_end = s;
      at_end.genes.extra.clear();
      set_path(at_end, gene.path, end);
      if (const std::string why = validate(at_end); !why.empty())
        return where + " at " + nlohmann::json(end).dump() + ", an end of its range: " + why;
    }
  }
  return {};
}

EpisodeSettings settings_for(const EpisodeSettings& base, const Genome& genome) {
  if (base.genes.extra.empty()) return base;
  const WalkingProblem problem(base.genes);
  if (const std::string why = problem.check(genome); !why.empty()) throw std::invalid_argument(why);
  nlohmann::json overrides = nlohmann::json::object();
  for (std::size_t i = 0; i < problem.extra().size(); ++i)
    overrides.merge_patch(override_of(problem.extra()[i].path, genome[cpg::kWeightGroups + i]));
  EpisodeSettings settings = base;
  apply_overrides(settings, overrides);
  return settings;
}

std::vector<double> extra_gene_values(const EpisodeSettings& settings) {
  std::vector<double> values;
  if (settings.genes.extra.empty()) return values;
  const nlohmann::json j = to_json(settings);
  for (const ExtraGene& gene : settings.genes.extra) {
    const nlohmann::json* at = &j;
    for (const std::string& part : split_path(gene.path)) {
      if (!at->is_object() || !at->contains(part)) throw std::invalid_argument("no episode setting '" + gene.path + "'");
      at = &(*at)[part];
    }
    if (!at->is_number()) throw std::invalid_argument("episode setting '" + gene.path + "' is not a number");
    values.push_back(at->get<double>());
  }
  return values;
}

Genome default_genome(const EpisodeSettings& settings) {
  Genome genome = WalkingProblem::default_genome();
  for (const double v : extra_gene_values(settings)) genome.push_back(v);
  return genome;
}

}  // namespace eros::evaluator
