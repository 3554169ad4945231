#include "ompl_infeas/proof/proof_file.h"

#include "ompl_infeas/core/parse_number.h"
#include "ompl_infeas/proof/intersection_points.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace ompl_infeas::proof
{
    namespace
    {
        // 2 added the level line; version 1 files (no level) load as level vertices.
        // Version 3 adds the local patches (proof/level_patches.h); a proof without them is still
        // written as version 2, byte for byte as before, so that readers of version 2 read it.
        // Version 4 adds the patches' shape (patch_shape; version 3's are Gaussian). A proof with
        // Gaussian patches is still written as version 3, and one without patches as version 2.
        // Version 5 adds the points line: "points computed" leaves the intersection points out
        // of the payload (proof/intersection_points.h computes them on reading), a quarter of
        // the size for a 6-DoF proof; it always names patch_shape when there are patches. Proofs
        // with their points stored are written as before.
        constexpr int kVersion = 5;
        constexpr int kVersionShapedPatches = 4;
        constexpr int kVersionGaussianPatches = 3;
        constexpr int kVersionWithoutPatches = 2;
        static_assert(sizeof(double) == 8, "IEEE doubles");

        std::uint64_t fnv1a(const std::string &bytes)
        {
            std::uint64_t h = 0xcbf29ce484222325ULL;
            for (unsigned char c : bytes)
            {
                h ^= c;
                h *= 0x100000001b3ULL;
            }
            return h;
        }

        bool littleEndian()
        {
            const std::uint16_t one = 1;
            unsigned char first = 0;
            std::memcpy(&first, &one, 1);
            return first == 1;
        }

        template <class T>
        void put(std::string &out, T value)
        {
            unsigned char bytes[sizeof(T)];
            std::memcpy(bytes, &value, sizeof(T));
            if (!littleEndian())
                std::reverse(bytes, bytes + sizeof(T));
            out.append(reinterpret_cast<const char *>(bytes), sizeof(T));
        }

        template <class T>
        T get(const std::string &in, std::size_t &at)
        {
            unsigned char bytes[sizeof(T)];
            std::memcpy(bytes, in.data() + at, sizeof(T));
            if (!littleEndian())
                std::reverse(bytes, bytes + sizeof(T));
            at += sizeof(T);
            T value;
            std::memcpy(&value, bytes, sizeof(T));
            return value;
        }

        void putMatrix(std::string &out, const Eigen::MatrixXd &m)  // row-major
        {
            for (Eigen::Index r = 0; r < m.rows(); ++r)
                for (Eigen::Index c = 0; c < m.cols(); ++c)
                    put<double>(out, m(r, c));
        }
    }  // namespace

    void saveProof(const InfeasibilityProof &p, const std::string &path, ProofPoints points)
    {
        const int n = p.dimension;
        std::string payload;
        putMatrix(payload, p.lower.transpose());
        putMatrix(payload, p.width.transpose());
        putMatrix(payload, p.matrix);
        putMatrix(payload, p.offset.transpose());
        putMatrix(payload, p.start.transpose());
        putMatrix(payload, p.goal.transpose());
        putMatrix(payload, p.supportVectors);
        putMatrix(payload, p.coefficients.transpose());
        const bool patched = p.patchCentres.rows() > 0;
        if (patched)
        {
            if (p.patchCentres.cols() != n || p.patchCoefficients.size() != p.patchCentres.rows())
                throw ProofFileError(path + ": the proof's patch centres and coefficients disagree");
            putMatrix(payload, p.patchCentres);
            putMatrix(payload, p.patchCoefficients.transpose());
        }
        for (const coxeter::EdgeKey &e : p.edges)
        {
            put<std::uint64_t>(payload, e.hi);
            put<std::uint64_t>(payload, e.lo);
        }
        const bool computed = points == ProofPoints::Computed;
        if (!computed)
            for (double v : p.points)
                put<double>(payload, v);
        const bool shaped = patched && (computed || p.patchShape != manifold::PatchShape::Gaussian);
        if (patched && manifold::patchShapeName(p.patchShape) == nullptr)
            throw ProofFileError(path + ": the proof's patch shape " + std::to_string(static_cast<int>(p.patchShape)) +
                                 " is neither Gaussian nor Wendland");
        const int version = computed  ? kVersion
                            : shaped  ? kVersionShapedPatches
                            : patched ? kVersionGaussianPatches
                                      : kVersionWithoutPatches;
        std::ostringstream header;
        header << std::setprecision(17) << "ompl_infeas proof\n"
               << "version " << version << "\n"
               << "dimension " << n << "\n"
               << "support_vectors " << p.supportVectors.rows() << "\n"
               << "edges " << p.edges.size() << "\n"
               << "lambda " << p.lambda << "\n"
               << "k " << p.k << "\n"
               << "gamma " << p.gamma << "\n"
               << "bias " << p.bias << "\n"
               << "value_at_start " << p.valueAtStart << "\n"
               << "value_at_goal " << p.valueAtGoal << "\n"
               << "inner_side " << p.innerSide << "\n"
               << "crossings " << p.crossings << "\n"
               << "cycles " << p.cycles << "\n"
               << "level " << p.level << "\n";
        if (patched)
            header << "patches " << p.patchCentres.rows() << "\n"
                   << "patch_gamma " << p.patchGamma << "\n";
        if (shaped)
            header << "patch_shape " << manifold::patchShapeName(p.patchShape) << "\n";
        if (computed)
            header << "points computed\n";
        if (!p.heldJoints.empty())
        {
            for (const std::string &name : p.heldJoints)
                if (name.empty() || name.find_first_of(", \n\r") != std::string::npos)
                    throw ProofFileError(path + ": held joint name '" + name.substr(0, 80) +
                                         "' cannot be written (empty, or with a comma, space or line break)");
            header << "held_joints ";
            for (std::size_t j = 0; j < p.heldJoints.size(); ++j)
                header << (j > 0 ? "," : "") << p.heldJoints[j];
            header << "\n";
        }
        header
               << "payload_bytes " << payload.size() << "\n"
               << "payload_fnv1a " << fnv1a(payload) << "\n"
               << "end_header\n";
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << header.str();
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        if (!out)
            throw ProofFileError(path + ": could not write the proof file");
    }

    InfeasibilityProof loadProof(const std::string &path, ProofPoints *held)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ProofFileError(path + ": cannot open the proof file");
        std::string line;
        if (!std::getline(in, line) || line != "ompl_infeas proof")
            throw ProofFileError(path + ": not an ompl_infeas proof file (first line is not 'ompl_infeas proof')");
        std::map<std::string, std::string> fields;
        bool ended = false;
        while (std::getline(in, line))
        {
            if (line == "end_header")
            {
                ended = true;
                break;
            }
            const auto space = line.find(' ');
            if (space == std::string::npos || fields.size() > 64)
                throw ProofFileError(path + ": malformed header line '" + line.substr(0, 80) + "'");
            fields[line.substr(0, space)] = line.substr(space + 1);
        }
        if (!ended)
            throw ProofFileError(path + ": truncated header (no end_header line)");
        auto field = [&](const std::string &key) -> const std::string & {
            const auto it = fields.find(key);
            if (it == fields.end())
                throw ProofFileError(path + ": header field '" + key + "' is missing");
            return it->second;
        };
        auto integer = [&](const std::string &key, long lo, long hi) {
            long v = 0;
            if (!parseWhole(field(key), v) || v < lo || v > hi)
                throw ProofFileError(path + ": header field '" + key + "' is '" + field(key) + "'; expected an integer in [" +
                                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
            return v;
        };
        auto real = [&](const std::string &key) {
            double v = 0;
            if (!parseWhole(field(key), v))
                throw ProofFileError(path + ": header field '" + key + "' is '" + field(key) + "'; expected a number");
            return v;
        };
        const long version = integer("version", 0, 1000000);
        if (version < 1 || version > kVersion)
            throw ProofFileError(path + ": format version " + field("version") + " is not supported (expected 1 to " +
                                 std::to_string(kVersion) + ")");
        InfeasibilityProof p;
        p.dimension = static_cast<int>(integer("dimension", 2, 8));
        const long sv = integer("support_vectors", 1, 100000000);
        const long edges = integer("edges", 0, 1000000000);
        p.lambda = real("lambda");
        p.k = static_cast<int>(integer("k", 1, 512));
        p.gamma = real("gamma");
        p.bias = real("bias");
        p.valueAtStart = real("value_at_start");
        p.valueAtGoal = real("value_at_goal");
        p.innerSide = field("inner_side");
        p.crossings = static_cast<int>(integer("crossings", 0, 2000000000));
        p.cycles = static_cast<int>(integer("cycles", 0, 2000000000));
        p.level = version >= 2 ? field("level") : "vertices";
        if (!isProofLevel(p.level))
            throw ProofFileError(path + ": header field 'level' is '" + p.level.substr(0, 40) +
                                 "'; expected vertices or certified");
        if (const auto held = fields.find("held_joints"); held != fields.end())
        {
            std::stringstream names(held->second);
            for (std::string name; std::getline(names, name, ',');)
            {
                if (name.empty() || name.find(' ') != std::string::npos)
                    throw ProofFileError(path + ": header field 'held_joints' is '" + held->second.substr(0, 80) +
                                         "'; expected joint names separated by commas");
                p.heldJoints.push_back(name);
            }
            if (p.heldJoints.empty())
                throw ProofFileError(path + ": header field 'held_joints' is empty; expected joint names");
        }
        // Versions 3 and 4 always have patches; version 5 names them only where there are some.
        const bool patchedVersion = version == 3 || version == 4 || (version >= 5 && fields.count("patches") > 0);
        const long patches = patchedVersion ? integer("patches", 1, 100000000) : 0;
        if (patches > 0)
            p.patchGamma = real("patch_gamma");
        if (patches > 0 && version >= 4)
        {
            const std::string &name = field("patch_shape");
            const std::optional<manifold::PatchShape> shape = manifold::patchShapeNamed(name);
            if (!shape)
                throw ProofFileError(path + ": header field 'patch_shape' is '" + name.substr(0, 40) +
                                     "'; expected gaussian or wendland");
            p.patchShape = *shape;
        }
        bool computed = false;
        if (version >= 5)
        {
            const std::string &points = field("points");
            if (points != "stored" && points != "computed")
                throw ProofFileError(path + ": header field 'points' is '" + points.substr(0, 40) +
                                     "'; expected stored or computed");
            computed = points == "computed";
        }
        const long bytes = integer("payload_bytes", 0, 1L << 40);
        const int n = p.dimension;
        const long expected = 8L * (5L * n + static_cast<long>(n) * n + (sv + patches) * (n + 1L)) + 16L * edges +
                              (computed ? 0L : 8L * edges * n);
        if (bytes != expected)
            throw ProofFileError(path + ": payload_bytes is " + std::to_string(bytes) + " but the header's sizes need " +
                                 std::to_string(expected));
        std::string payload(static_cast<std::size_t>(bytes), '\0');
        in.read(payload.data(), bytes);
        if (in.gcount() != bytes)
            throw ProofFileError(path + ": truncated: the payload has " + std::to_string(in.gcount()) + " of " +
                                 std::to_string(bytes) + " bytes");
        if (in.peek() != std::ifstream::traits_type::eof())
            throw ProofFileError(path + ": trailing bytes after the payload");
        if (std::to_string(fnv1a(payload)) != field("payload_fnv1a"))
            throw ProofFileError(path + ": corrupted: the payload's checksum does not match payload_fnv1a");
        std::size_t at = 0;
        auto vector = [&](Eigen::VectorXd &v, long size) {
            v.resize(size);
            for (long i = 0; i < size; ++i)
                v(i) = get<double>(payload, at);
        };
        vector(p.lower, n);
        vector(p.width, n);
        p.matrix.resize(n, n);
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c)
                p.matrix(r, c) = get<double>(payload, at);
        vector(p.offset, n);
        vector(p.start, n);
        vector(p.goal, n);
        p.supportVectors.resize(sv, n);
        for (long r = 0; r < sv; ++r)
            for (int c = 0; c < n; ++c)
                p.supportVectors(r, c) = get<double>(payload, at);
        vector(p.coefficients, sv);
        p.patchCentres.resize(patches, n);
        for (long r = 0; r < patches; ++r)
            for (int c = 0; c < n; ++c)
                p.patchCentres(r, c) = get<double>(payload, at);
        vector(p.patchCoefficients, patches);
        p.edges.resize(static_cast<std::size_t>(edges));
        for (auto &e : p.edges)
        {
            e.hi = get<std::uint64_t>(payload, at);
            e.lo = get<std::uint64_t>(payload, at);
        }
        if (held != nullptr)
            *held = computed ? ProofPoints::Computed : ProofPoints::Stored;
        if (!computed)
        {
            p.points.resize(static_cast<std::size_t>(edges * n));
            for (double &v : p.points)
                v = get<double>(payload, at);
            return p;
        }
        try
        {
            p.points = intersectionPoints(p);
        }
        catch (const std::exception &e)
        {
            throw ProofFileError(path + ": its intersection points (points computed) cannot be computed: " + e.what());
        }
        return p;
    }
}  // namespace ompl_infeas::proof
