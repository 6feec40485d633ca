#include "studies/design/design.hpp"

#include <cmath>
#include <numeric>
#include <iterator>
#include <stdexcept>

#include <boost/random/sobol.hpp>

#include "studies/design/random.hpp"

namespace spinfin::studies {

struct SampleSet::SobolPoints {
  boost::random::sobol sequence;    // 2 d dimensions, at its start; copied and moved per sample
  std::vector<std::uint64_t> shift;  // one random digital shift (xor) per dimension
};

SampleSet::SampleSet(std::vector<Parameter> params_in, const DesignSpec& spec, std::uint64_t domain_salt)
    : params_(std::move(params_in)), spec_(spec), salt_(domain_salt) {
  const auto& params = params_;
  switch (spec_.type) {
    case DesignType::grid:
      size_ = 1;
      for (const auto& p : params) size_ *= p.values.size();
      break;
    case DesignType::zip:
      size_ = params.front().values.size();
      break;
    case DesignType::one_at_a_time:
      for (std::size_t d = 0; d < params.size(); ++d)
        for (std::size_t v = 0; v < params[d].values.size(); ++v)
          if (params[d].values[v] != params[d].nominal) oat_steps_.emplace_back(d, v);
      size_ = 1 + oat_steps_.size();
      break;
    case DesignType::latin_hypercube: {
      size_ = spec_.samples;
      if (size_ > UINT32_MAX) throw std::invalid_argument("latin_hypercube: more than 2^32 samples");
      lhs_strata_.resize(params.size());
      for (std::size_t d = 0; d < params.size(); ++d) {  // Fisher-Yates on the dimension's own stream
        auto& perm = lhs_strata_[d];
        perm.resize(size_);
        std::iota(perm.begin(), perm.end(), 0U);
        Stream s(stream_seed(spec_.seed, d, kLhsDomain ^ salt_));
        for (std::uint64_t i = size_ - 1; i > 0; --i) std::swap(perm[i], perm[s.below(i + 1)]);
      }
      break;
    }
    case DesignType::monte_carlo:
      size_ = spec_.samples;
      break;
    case DesignType::sobol: {
      const std::size_t dims = 2 * params.size();
      size_ = spec_.samples * (params.size() + 2);
      auto points = std::make_shared<SobolPoints>(SobolPoints{boost::random::sobol(dims), {}});
      for (std::size_t k = 0; k < dims; ++k) points->shift.push_back(Stream(stream_seed(spec_.seed, k, kSobolDomain ^ salt_)).bits());
      sobol_ = std::move(points);
      break;
    }
  }
}

std::uint64_t SampleSet::stream_seed_of(std::uint64_t index) const {
  return stream_seed(spec_.seed, index, kSampleDomain ^ salt_);
}

std::vector<nlohmann::json> SampleSet::sample(std::uint64_t index) const {
  if (index >= size_) throw std::out_of_range("sample index beyond the design");
  const auto& params = params_;
  std::vector<nlohmann::json> v(params.size());
  switch (spec_.type) {
    case DesignType::grid: {
      std::uint64_t rest = index;
      for (std::size_t d = params.size(); d-- > 0;) {
        const std::uint64_t n = params[d].values.size();
        v[d] = params[d].values[rest % n];
        rest /= n;
      }
      break;
    }
    case DesignType::zip:
      for (std::size_t d = 0; d < params.size(); ++d) v[d] = params[d].values[index];
      break;
    case DesignType::one_at_a_time:
      for (std::size_t d = 0; d < params.size(); ++d) v[d] = params[d].nominal;
      if (index > 0) {
        const auto [d, k] = oat_steps_[index - 1];
        v[d] = params[d].values[k];
      }
      break;
    case DesignType::latin_hypercube: {
      Stream s(stream_seed_of(index));
      const double n = static_cast<double>(size_);
      for (std::size_t d = 0; d < params.size(); ++d) {
        double u = (lhs_strata_[d][index] + s.uniform01()) / n;  // inside stratum [k/N, (k+1)/N)
        u = std::fmin(u, 0x1.fffffffffffffp-1);                   // rounding must not reach 1
        v[d] = params[d].distribution->draw(u);
      }
      break;
    }
    case DesignType::monte_carlo: {
      Stream s(stream_seed_of(index));
      for (std::size_t d = 0; d < params.size(); ++d) v[d] = params[d].distribution->draw(s.uniform01());
      break;
    }
    case DesignType::sobol: {
      const std::size_t dims = params.size();
      const std::uint64_t base = index / (dims + 2), row = index % (dims + 2);
      boost::random::sobol point = sobol_->sequence;
      point.seed(base);  // boost's point `base` is the sequence's point base + 1 (the zero point skipped)
      std::vector<double> u(2 * dims);
      for (std::size_t k = 0; k < u.size(); ++k)  // 53 bits, centred in their cell: never 0 or 1
        u[k] = (static_cast<double>((point() ^ sobol_->shift[k]) >> 11) + 0.5) * 0x1p-53;
      for (std::size_t d = 0; d < dims; ++d) v[d] = params[d].distribution->draw(u[sobol_row_takes_b(row, d) ? dims + d : d]);
      break;
    }
  }
  return v;
}

Design::Design(const Study& study) : outer_(study.parameters, study.design) {
  if (study.inner) inner_.emplace(study.inner->parameters, study.inner->design, kInnerDomain);
}

std::vector<nlohmann::json> Design::sample(std::uint64_t index) const {
  if (index >= size()) throw std::out_of_range("sample index beyond the design");
  const auto [o, j] = split(index);
  std::vector<nlohmann::json> v = outer_.sample(o);
  if (inner_) {
    std::vector<nlohmann::json> w = inner_->sample(j);
    v.insert(v.end(), std::make_move_iterator(w.begin()), std::make_move_iterator(w.end()));
  }
  return v;
}

std::uint64_t Design::stream_seed_of(std::uint64_t index) const {
  const auto [o, j] = split(index);
  return inner_ ? inner_->stream_seed_of(j) : outer_.stream_seed_of(o);
}

std::vector<nlohmann::json> inner_documents(const Study& study, const nlohmann::json& outer_doc) {
  if (!study.inner) throw std::invalid_argument("inner_documents: the study has no inner design");
  const SampleSet inner(study.inner->parameters, study.inner->design, kInnerDomain);
  std::vector<const Parameter*> params;
  for (const auto& p : study.inner->parameters) params.push_back(&p);
  std::vector<nlohmann::json> docs;
  docs.reserve(inner.size());
  for (std::uint64_t j = 0; j < inner.size(); ++j) {
    nlohmann::json doc = outer_doc;
    apply_parameters(doc, params, inner.sample(j));
    docs.push_back(std::move(doc));
  }
  return docs;
}

}  // namespace spinfin::studies
