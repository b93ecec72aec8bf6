// Segment 3 JSON: the modes as printed, plus the system layout and one entry
// per complex mode.
#include "dynalist/report/json_system.hpp"

#include "dynalist/report/json_modes.hpp"
#include "dynalist/report/modes_listing.hpp"

namespace dynalist::report {

JsonObject system_json(const SystemSummary& s, const solve::EigenResult& eigen, const solve::ModalData& modal) {
  const CVec& values = eigen.modes.eigenvalues;
  const std::vector<ModeSummary> summary = summarize_modes(values, modal.u_vectors);
  JsonObject object = modes_json(eigen, modal.u_vectors, nullptr, summary);
  nlohmann::json& j = object.tree;
  j["segment"] = 3;
  nlohmann::json names = nlohmann::json::array();
  for (double n : s.names) names.push_back(model::component_name(n));
  j["components"] = names;
  j["nrowg"] = s.nrowg;
  j["nu"] = s.nu;
  j["ncolt"] = eigen.modes.eigenvalues.size();
  nlohmann::json dep = nlohmann::json::array();
  for (int p : s.kdep) dep.push_back(p + 1);
  j["dependent_p"] = dep;
  j["truncated"] = modal.truncated;
  nlohmann::json rows = nlohmann::json::array();
  int row = 0;
  for (const auto& group : table_groups(values, TableRows::per_pair)) {
    const ModeSummary& m = summary[static_cast<std::size_t>(group.front())];
    rows.push_back({{"number", ++row},
                    {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                    {"magnitude", m.magnitude},
                    {"frequency_hz", m.frequency_hz},
                    {"damping_ratio", m.damping_ratio},
                    {"principal_u", m.principal_u}});
  }
  j["complex_modes"] = rows;
  nlohmann::json blocks = nlohmann::json::array();
  for (const solve::ModalBlock& b : modal.blocks) {
    nlohmann::json members = nlohmann::json::array();
    for (int k : b.modes) members.push_back(k + 1);
    blocks.push_back({{"modes", members}, {"condition", b.condition}});
  }
  j["near_defective_blocks"] = blocks;
  return object;
}

nlohmann::json sparse_system_json(const SystemSummary& s, const SparseSystemSizes& sizes,
                                  const LeastDampedTable& table) {
  nlohmann::json j;
  j["segment"] = 3;
  j["system_method"] = "sparse";
  nlohmann::json names = nlohmann::json::array();
  for (double n : s.names) names.push_back(model::component_name(n));
  j["components"] = names;
  j["nrowg"] = s.nrowg;
  j["nu"] = s.nu;
  j["nctots"] = sizes.nctots;
  j["dof"] = sizes.dof;
  j["nnz"] = {{"stiffness", sizes.nnz_k}, {"damping", sizes.nnz_c}, {"mass", sizes.nnz_m}};
  j["ncolt"] = 0;
  nlohmann::json dep = nlohmann::json::array();
  for (int p : s.kdep) dep.push_back(p + 1);
  j["dependent_p"] = dep;
  j["truncated"] = false;
  nlohmann::json rows = nlohmann::json::array();
  if (table.modes && table.u_vectors) {
    const CVec& values = table.modes->eigenvalues;
    const auto summary = summarize_modes(values, *table.u_vectors);
    for (std::size_t k = 0; k < summary.size(); ++k) {
      const ModeSummary& m = summary[k];
      const auto kk = static_cast<Eigen::Index>(k);
      rows.push_back({{"number", k + 1},
                      {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                      {"magnitude", m.magnitude},
                      {"frequency_hz", m.frequency_hz},
                      {"damping_ratio", m.damping_ratio},
                      {"principal_u", m.principal_u},
                      {"residual", table.modes->residuals.size() > kk ? table.modes->residuals(kk) : 0.0}});
    }
  }
  j["least_damped"] = rows;
  return j;
}

}  // namespace dynalist::report
