#include "railwear/wear/WearHistogram.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "railwear/contact/Error.h"

namespace railwear {

WearHistogram::WearHistogram(double arcLength, double width) : arcLength_(arcLength), width_(width) {
    if (!(width > 0.0) || !(arcLength > width))
        throw Error("the wear accumulation interval must be positive and shorter than the profile",
                    "", 0, "width of wear accumulation interval");
    volumes_.assign(static_cast<std::size_t>(std::ceil(arcLength / width)), 0.0);
}

void WearHistogram::add(double arc, double volume) {
    const double bin = std::floor(std::clamp(arc, 0.0, arcLength_) / width_);
    volumes_[std::min(static_cast<std::size_t>(bin), volumes_.size() - 1)] += volume;
}

double WearHistogram::add(const ContactPatch& p, const WearModel& model, double duration,
                          WornSurface surface) {
    const std::vector<double>& arcs = surface == WornSurface::Wheel ? p.stripWheelArc : p.stripRailArc;
    double total = 0.0;
    WearElement e;
    e.speed = p.speed;
    for (int j = 0; j < p.strips; ++j) {
        double rate = 0.0;  // Σ depth rate × area along the strip [m³/s]
        for (int k = 0; k < p.elementsPerStrip; ++k) {
            const int i = p.index(j, k);
            e.pressure = p.pressure[i];
            e.traction = std::sqrt(p.tractionX[i] * p.tractionX[i] + p.tractionEta[i] * p.tractionEta[i]);
            e.slip = std::sqrt(p.slipX[i] * p.slipX[i] + p.slipEta[i] * p.slipEta[i]);
            e.powerDensity = p.powerDensity[i];
            rate += model.depthRate(e);
        }
        const double volume = rate * p.elementArea(j) * duration;
        add(arcs[j], volume);
        total += volume;
    }
    return total;
}

void WearHistogram::add(const WearHistogram& other, double weight) {
    if (other.volumes_.size() != volumes_.size() || other.width_ != width_)
        throw Error("wear histograms of different binning cannot be combined");
    for (std::size_t i = 0; i < volumes_.size(); ++i) volumes_[i] += weight * other.volumes_[i];
}

WearHistogram WearHistogram::stretchedTo(double arcLength) const {
    WearHistogram out(arcLength, width_);
    const double stretch = arcLength / arcLength_;
    for (std::size_t i = 0; i < volumes_.size(); ++i)
        if (volumes_[i] != 0.0) out.add(centre(i) * stretch, volumes_[i]);
    return out;
}

void WearHistogram::scale(double factor) {
    for (double& v : volumes_) v *= factor;
}

void WearHistogram::clear() { std::fill(volumes_.begin(), volumes_.end(), 0.0); }

double WearHistogram::total() const { return std::accumulate(volumes_.begin(), volumes_.end(), 0.0); }

double WearHistogram::largest() const {
    return volumes_.empty() ? 0.0 : *std::max_element(volumes_.begin(), volumes_.end());
}

}  // namespace railwear
