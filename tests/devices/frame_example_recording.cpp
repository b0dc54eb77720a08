// Writes the example board's recording (tests/data/board-example-be.bin) and the samples it
// encodes (board-example-be.csv): two seconds of the core simulator at 1 kHz through
// resources/profiles/board-example-be.json, the table turning through the encoder's wrap and
// its index; the capture starts inside a frame and frame 500 is damaged, as on a real link.
//     build/bin/frame_example_recording resources/profiles/board-example-be.json tests/data
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/simulator.h"
#include "devices/protocol/frame_profile.h"
#include "devices/protocol/profile_encoder.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: frame_example_recording PROFILE OUTPUT_DIR\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    nf::protocol::FrameProfile profile;
    if (const std::string e = nf::protocol::parseFrameProfile(text.str(), profile); !e.empty()) {
        std::fprintf(stderr, "%s: %s\n", argv[1], e.c_str());
        return 1;
    }
    nf::SimulationConfig config;
    config.site.latitude_rad = 30.0 * std::numbers::pi / 180;
    config.instrument.counts_per_turn = profile.countsPerTurn;
    config.instrument.sample_rate_hz = profile.sampleRateHz;
    config.gyro.arw_rad_sqrt_s = 0.003 * std::numbers::pi / 180 / 60;
    config.azimuth_rad = 1.0;
    config.duration_s = 1.999;
    config.start_angle_rad = 350.0 * std::numbers::pi / 180;
    config.sequence_start = 65000;  // the board's 16-bit sequence wraps in the recording too
    config.temperature_c = 31.3;
    config.seed = 16;
    if (const std::string e = nf::validate(config); !e.empty()) {
        std::fprintf(stderr, "%s\n", e.c_str());
        return 1;
    }
    nf::Simulator sim(config);
    std::vector<nf::Sample> samples(sim.totalSamples());
    samples.resize(sim.generate(samples));

    nf::protocol::ProfileFrameEncoder encoder(profile);
    std::vector<std::uint8_t> bytes;
    std::ofstream csv(std::string(argv[2]) + "/board-example-be.csv");
    csv << "sequence,time_us,gyro_count,encoder_count,flags,temperature_c,tilt_x_rad,tilt_y_rad\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const nf::Sample& s = samples[i];
        const std::size_t start = bytes.size();
        encoder.append(s, bytes);
        if (i == 500) bytes[start + 9] ^= 0x04;
        char line[256];
        std::snprintf(line, sizeof line, "%u,%u,%u,%u,%u,%.9g,%.9g,%.9g\n", s.sequence, s.time_us, s.gyro_count,
                      s.encoder_count, unsigned{s.flags}, double{s.temperature_c}, double{s.tilt_x_rad},
                      double{s.tilt_y_rad});
        csv << line;
    }
    std::ofstream bin(std::string(argv[2]) + "/board-example-be.bin", std::ios::binary);
    const std::size_t cut = 17;  // the capture began 17 bytes into a frame
    std::vector<std::uint8_t> before(bytes.begin(), bytes.begin() + 30);
    bin.write(reinterpret_cast<const char*>(before.data() + cut), static_cast<std::streamsize>(before.size() - cut));
    bin.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    std::printf("%zu samples, %zu bytes\n", samples.size(), bytes.size() + before.size() - cut);
    return 0;
}
