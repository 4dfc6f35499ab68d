#include "shr/registration/registration_setup.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

// A synthetic sample of the default model with its own shape, and files a detector would name.
class Setup : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::default_model()) GTEST_SKIP() << "the default model (npm package) is not available here";
    SynthConfig c;
    c.occlusion_levels = {0.09f};
    sample_ = synthesize(*test::default_model(), "default", c, 31, 0);
    dir_ = test::scratch_dir();
  }
  // A visibility model told apart by its t2.
  std::string visibility_file(const std::string& name, float t2) const {
    VisibilityModel m;
    m.t2 = t2;
    const std::string path = (dir_ / name).string();
    save_visibility_model(m, path);
    return path;
  }
  std::string references_file(const std::string& name) const {
    const std::string path = (dir_ / name).string();
    save_reference_database(build_reference_database({sample_}), path);
    return path;
  }
  void name_in_provenance(const std::string& visibility, const std::string& references) {
    sample_.provenance =
        nlohmann::json{{"maps", {{"visibility", visibility}, {"references", references}}}}.dump();
  }
  Sample sample_;
  std::filesystem::path dir_;
};

TEST_F(Setup, VisibilityIsTheUsersElseTheDetectorsElseTheShippedOne) {
  const float shipped = default_visibility_model().t2;
  EXPECT_FLOAT_EQ(RegistrationSetup().visibility_for(sample_).t2, shipped);
  name_in_provenance(visibility_file("detector.json", 0.61f), references_file("refs.json"));
  EXPECT_FLOAT_EQ(RegistrationSetup().visibility_for(sample_).t2, 0.61f);
  RegistrationSettings named;
  named.visibility = visibility_file("user.json", 0.23f);
  EXPECT_FLOAT_EQ(RegistrationSetup(named).visibility_for(sample_).t2, 0.23f);
}

TEST_F(Setup, ReferencesAreTheUsersElseTheDetectorsElseNone) {
  EXPECT_EQ(RegistrationSetup().references_for(sample_), nullptr);
  const std::string detector = references_file("detector.json");
  name_in_provenance(visibility_file("v.json", 0.4f), detector);
  const ReferenceDatabase* from_maps = RegistrationSetup().references_for(sample_);
  ASSERT_NE(from_maps, nullptr);
  EXPECT_EQ(from_maps, maps_reference_database(sample_).get()) << "the maps' own, loaded once";
  RegistrationSettings named;
  named.references = references_file("user.json");
  const RegistrationSetup user(named);
  ASSERT_NE(user.references_for(sample_), nullptr);
  EXPECT_NE(user.references_for(sample_), from_maps);
}

// Networks told apart by one bias of the first network.
TEST_F(Setup, PolicyNetworksAreTheUsersElseTheDetectorsElseTheShippedOnes) {
  const auto networks_file = [&](const std::string& name, float bias) {
    PolicySet set = load_policy_set(default_policy_path());
    set.networks.front().fc_bias.front()[0] = bias;
    const std::string path = (dir_ / name).string();
    save_policy_set(path, set);
    return path;
  };
  const auto bias = [](const PolicySet& set) { return set.networks.front().fc_bias.front()[0]; };
  const float shipped = bias(load_policy_set(default_policy_path()));
  EXPECT_FLOAT_EQ(bias(RegistrationSetup().networks_for(&sample_)), shipped);
  sample_.provenance = nlohmann::json{{"maps", {{"policy", networks_file("detector.json", 7.5f)}}}}.dump();
  EXPECT_FLOAT_EQ(bias(RegistrationSetup().networks_for(&sample_)), 7.5f);
  EXPECT_FLOAT_EQ(bias(RegistrationSetup().networks_for(nullptr)), shipped);
  RegistrationSettings named;
  named.policy_file = networks_file("user.json", -2.5f);
  EXPECT_FLOAT_EQ(bias(RegistrationSetup(named).networks_for(&sample_)), -2.5f);
}

TEST_F(Setup, NamedFilesThatDoNotLoadAreErrorsNamingThem) {
  RegistrationSettings s;
  s.visibility = "/nonexistent/v.json";
  EXPECT_NE(test::error_message([&] { RegistrationSetup{s}; }).find("/nonexistent/v.json"),
            std::string::npos);
  s = {};
  s.policy_file = "/nonexistent/p.json";
  EXPECT_EQ(test::error_message([&] { RegistrationSetup{s}; }),
            "/nonexistent/p.json: cannot open policy file");
  // Not asked for, the networks are not loaded, and asking for them then says so.
  const RegistrationSetup greedy_only(s, {PolicyKind::Greedy});
  EXPECT_FALSE(greedy_only.has_networks());
  EXPECT_EQ(test::error_message([&] { greedy_only.make_policy(PolicyKind::Network); }),
            "no policy networks were loaded");
}

TEST_F(Setup, PoliciesAreMadeByKindAndNamedAsTheCommandLineNamesThem) {
  const RegistrationSetup setup;
  ASSERT_TRUE(setup.has_networks()) << setup.problems();
  EXPECT_EQ(setup.problems(), "");
  for (PolicyKind k : kPolicyKinds) {
    EXPECT_EQ(setup.make_policy(k)->name(), policy_kind_name(k));
    EXPECT_EQ(policy_kind_from_name(policy_kind_name(k)), k);
  }
  EXPECT_EQ(policy_kind_names(), (std::vector<std::string>{"network", "greedy", "random"}));
  EXPECT_FALSE(policy_kind_from_name("best"));
}

// The default model with one identity component, and the sample's coefficient for it.
TEST_F(Setup, TheSampleIsRegisteredInItsOwnShapeUnlessAnotherModelOrTheMeanIsAsked) {
  FaceModel model = *test::default_model();
  model.identity = LinearBasis{Eigen::MatrixXf::Ones(3 * model.vertex_count(), 1),
                               Eigen::VectorXf::Ones(1), {}};
  sample_.truth->identity = Eigen::VectorXf::Constant(1, 2.0f);
  const Eigen::Matrix3Xf own = model.mean.array() + 2.0f;
  EXPECT_TRUE(RegistrationSetup().model_for(sample_, model).vertices.isApprox(own));
  RegistrationSettings generic;
  generic.generic = true;
  EXPECT_TRUE(RegistrationSetup(generic).model_for(sample_, model).vertices.isApprox(model.mean));
  RegistrationSettings other;
  other.model = "default";  // a model the user names has no coefficients of this sample
  EXPECT_TRUE(RegistrationSetup(other).model_for(sample_, model).vertices.isApprox(model.mean));
  EXPECT_EQ(RegistrationSetup(other).model_reference(sample_), "default");
  sample_.truth->model = "/models/own.h5";
  EXPECT_EQ(RegistrationSetup().model_reference(sample_), "/models/own.h5");
  EXPECT_EQ(RegistrationSetup(other).model_reference(sample_), "default");
  sample_.truth.reset();  // a photo
  EXPECT_EQ(RegistrationSetup().model_reference(sample_), "default");
  EXPECT_TRUE(RegistrationSetup().model_for(sample_, model).vertices.isApprox(model.mean));
}

TEST_F(Setup, FaceModelsAreLoadedOncePerReference) {
  const RegistrationSetup setup;
  EXPECT_EQ(setup.face_model(sample_), RegistrationSetup().face_model(sample_));
  sample_.truth->model = "/nonexistent/face.h5";
  EXPECT_EQ(test::error_message([&] { setup.face_model(sample_); }),
            "/nonexistent/face.h5: no such file");
}

TEST_F(Setup, RegistersWithTheRulesChoices) {
  name_in_provenance(visibility_file("detector.json", 0.4f), references_file("refs.json"));
  const RegistrationSetup setup;
  const RegistrationModel m = setup.model_for(sample_);
  const RegistrationInput in = setup.input_for(sample_, m);
  EXPECT_EQ(&in.visibility, &setup.visibility_for(sample_));
  EXPECT_EQ(in.references, setup.references_for(sample_));
  GreedyPolicy greedy;
  const Trace direct = refine(in, greedy, setup.settings().params);
  const Trace t = setup.register_sample(sample_, m, PolicyKind::Greedy);
  EXPECT_EQ(t.policy, "greedy");
  EXPECT_EQ(t.best.score.s, direct.best.score.s);
}

}  // namespace
}  // namespace shr
