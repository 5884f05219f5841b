// The learn.* and bo.* keys of the schema (docs/model.md, docs/learning.md): MADDPG's
// hyperparameters, the training schedule, and the BO action estimator. Defaults are docs/model.md's
// table; the keys the paper leaves open are documented choices (docs/learning.md, docs/model.md).
#include <string>
#include <utility>
#include <vector>

#include "common/io/config_schema.h"
#include "common/io/config_schema_fields.h"

namespace skyweave {
namespace {

using namespace schema_fields;

// A list of layer widths, e.g. [64, 64].
template <class Access>
SchemaEntry widths(std::string key, Access access, std::string description) {
  const std::string allowed = "a list of 1 to 8 integers in [1, 4096]";
  return {std::move(key),
          "list of integers",
          "[64, 64]",
          "",
          allowed,
          std::move(description),
          [access, allowed](const ConfigValue& v, ConfigDraft& d) {
            require_list(v, allowed);
            if (v.node.size() < 1 || v.node.size() > 8) {
              config_fail(v.origin, v.key, std::to_string(v.node.size()) + " layers", allowed);
            }
            std::vector<int> sizes;
            for (std::size_t i = 0; i < v.node.size(); ++i) {
              sizes.push_back(
                  static_cast<int>(read_integer(element_value(v, i), Range::closed(1, 4096))));
            }
            access(d.config) = std::move(sizes);
          },
          [access](const Config& c) {
            YAML::Node node(YAML::NodeType::Sequence);
            for (int w : access(c)) node.push_back(text_node(std::to_string(w)));
            node.SetStyle(YAML::EmitterStyle::Flow);
            return node;
          }};
}

}  // namespace

std::vector<SchemaEntry> learn_schema() {
  const Range positive = Range::positive(), non_negative = Range::non_negative();
  const Range unit = Range::closed(0, 1);
  return {
      choice("learn.algo", SKYWEAVE_FIELD(learn.algo), "none",
             std::vector<std::pair<std::string, Algo>>{{"none", Algo::kNone},
                                                       {"bo", Algo::kBo},
                                                       {"layered", Algo::kLayered},
                                                       {"joint", Algo::kJoint},
                                                       {"bo_maddpg", Algo::kBoMaddpg}},
             "none = scripted policies; bo = BO only; layered = MADDPG + EDA-NF; joint = MADDPG "
             "picks the next hop too; bo_maddpg = Algorithm 2 (also --algo)"),
      number("learn.actor_lr", SKYWEAVE_FIELD(learn.actor_lr), "1e-3", "", positive,
             "actor learning rate (Adam)"),
      number("learn.critic_lr", SKYWEAVE_FIELD(learn.critic_lr), "1e-4", "", positive,
             "critic learning rate (Adam)"),
      number("learn.gamma", SKYWEAVE_FIELD(learn.gamma), "0.95", "", unit, "discount gamma"),
      number("learn.tau", SKYWEAVE_FIELD(learn.tau), "0.01", "", Range::closed(0, 1),
             "soft target update tau_s"),
      integer("learn.batch", SKYWEAVE_FIELD(learn.batch), "256", "transitions",
              Range::closed(1, 65536), "replay batch per gradient step"),
      integer("learn.replay_capacity", SKYWEAVE_FIELD(learn.replay_capacity), "1e6", "transitions",
              Range::closed(1, 1e8), "replay buffer capacity"),
      widths("learn.actor_hidden", SKYWEAVE_FIELD(learn.actor_hidden),
             "actor hidden layer widths (ReLU; tanh output)"),
      widths("learn.critic_hidden", SKYWEAVE_FIELD(learn.critic_hidden),
             "critic hidden layer widths (ReLU; linear output)"),
      integer("learn.warmup", SKYWEAVE_FIELD(learn.warmup), "0", "transitions",
              Range::closed(0, 1e8),
              "transitions in the replay before the first update; 0 = one batch"),
      number("learn.noise_sigma", SKYWEAVE_FIELD(learn.noise_sigma), "0.1", "", non_negative,
             "Gaussian action noise sigma while training"),
      number("learn.epsilon", SKYWEAVE_FIELD(learn.epsilon), "0.1", "", unit,
             "probability of a uniform random action while training"),
      number("learn.actor_reg", SKYWEAVE_FIELD(learn.actor_reg), "0", "", non_negative,
             "weight c of the actor loss term c mean z^2 on its pre-tanh outputs; 0 = none"),
      integer("learn.sync_every", SKYWEAVE_FIELD(learn.sync_every), "10", "slots",
              Range::closed(1, 1e6), "slots between the BS's policy broadcasts"),
      integer("learn.checkpoint_every", SKYWEAVE_FIELD(learn.checkpoint_every), "10", "episodes",
              Range::closed(0, 1e6), "training episodes between checkpoints; 0 = none"),
      integer("learn.eval_every", SKYWEAVE_FIELD(learn.eval_every), "0", "episodes",
              Range::closed(0, 1e6),
              "training episodes between evaluations; 0 = none (also --eval-every)"),
      integer("learn.eval_episodes", SKYWEAVE_FIELD(learn.eval_episodes), "1", "episodes",
              Range::closed(1, 1e4), "noise-free episodes per evaluation (also --eval-episodes)"),
      integer("learn.threads", SKYWEAVE_FIELD(learn.threads), "1", "", Range::closed(1, 64),
              "threads of the BS's MADDPG update (agents in parallel; results identical)"),
      integer("bo.window", SKYWEAVE_FIELD(bo.window), "20", "samples", Range::closed(1, 1000),
              "samples (position, sensed bits) the GP keeps"),
      number("bo.length_scale", SKYWEAVE_FIELD(bo.length_scale), "1", "normalized", positive,
             "RBF kernel length scale"),
      number("bo.noise", SKYWEAVE_FIELD(bo.noise), "1e-2", "Mbit^2", positive,
             "GP observation noise variance"),
      choice("bo.optimizer", SKYWEAVE_FIELD(bo.optimizer), "bobyqa",
             names({"bobyqa", "cobyla", "sbplx", "bobyqa_polar", "sbplx_polar", "direct_l"}),
             "NLopt algorithm maximizing EI over the reachable disk"),
      integer("bo.max_evaluations", SKYWEAVE_FIELD(bo.max_evaluations), "50", "per start",
              Range::closed(1, 1e5), "EI evaluations per optimizer start"),
      integer("bo.random_starts", SKYWEAVE_FIELD(bo.random_starts), "2", "", Range::closed(0, 100),
              "random optimizer starts besides the centre and the best sample"),
      number("bo.xtol", SKYWEAVE_FIELD(bo.xtol), "1e-7", "normalized", positive,
             "optimizer's absolute tolerance on the point"),
      number("bo.xi", SKYWEAVE_FIELD(bo.xi), "0", "Mbit", non_negative,
             "EI exploration offset (eq. 23 has none)"),
  };
}

}  // namespace skyweave
