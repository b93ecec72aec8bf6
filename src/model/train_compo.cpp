// TRAIN entry point that reads namelist COMPO, then calls the builder.
#include "dynalist/model/builders.hpp"
#include "dynalist/model/comgen.hpp"

namespace dynalist::model {

ComponentModel build_train(const deck::GroupValues& compo, const deck::TrainInput& cards, Diagnostics& diags) {
  std::vector<UpdatedTerm> updates;  // TRAIN marks updates on its cards, not through UPDATE
  return build_train(generated_base(compo, nullptr, updates), cards, diags);
}

}  // namespace dynalist::model
