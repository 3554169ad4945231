#include "ompl_infeas/render/viewer_html.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/render/viewer_page.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::render
{
    namespace
    {
        void number(std::ostringstream &out, double v)
        {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.6g", v);
            out << buf;
        }

        void array(std::ostringstream &out, const double *v, int count)
        {
            out << '[';
            for (int i = 0; i < count; ++i)
            {
                if (i > 0)
                    out << ',';
                number(out, v[i]);
            }
            out << ']';
        }

        std::string escaped(const std::string &s)
        {
            std::string e;
            for (const char c : s)
            {
                if (c == '"' || c == '\\')
                    e += '\\';
                if (c == '<')
                {
                    e += "\\u003c";  // never close the script element from inside the data
                    continue;
                }
                if (static_cast<unsigned char>(c) < 0x20)
                    continue;
                e += c;
            }
            return e;
        }

        void frame(std::ostringstream &out, const scene::Scene &s, const double *q, const std::string &label)
        {
            const auto view = s.view();
            scene::RigidTransform<double> poses[scene::kMaxLinks];
            scene::forwardKinematics(view, q, poses);
            out << "{\"label\":\"" << escaped(label) << "\",\"spheres\":[";
            for (int k = 0; k < view.sphereCount; ++k)
            {
                double c[4];
                scene::sphereCentre(view, poses, k, c);
                c[3] = view.spheres[k].radius;
                if (k > 0)
                    out << ',';
                array(out, c, 4);
            }
            out << "]}";
        }
    }  // namespace

    std::string viewerJson(const PictureInput &in, std::size_t maxProofFrames)
    {
        const scene::Scene &s = *in.scene;
        std::ostringstream out;
        out << "{\"name\":\"" << escaped(s.name) << "\",\"obstacles\":[";
        for (std::size_t k = 0; k < s.obstacles.size(); ++k)
        {
            const auto &o = s.obstacles[k];
            if (k > 0)
                out << ',';
            const char *type = o.type == scene::kBox ? "box" : o.type == scene::kCylinder ? "cylinder" : "sphere";
            out << "{\"type\":\"" << type << "\",\"name\":\""
                << escaped(k < s.obstacleNames.size() ? s.obstacleNames[k] : "") << "\",\"size\":";
            array(out, o.size, 3);
            out << ",\"rotation\":";
            array(out, o.pose.r, 9);
            out << ",\"translation\":";
            array(out, o.pose.t, 3);
            out << '}';
        }
        out << "],\"frames\":[";
        frame(out, s, s.start.data(), "start");
        out << ',';
        frame(out, s, s.goal.data(), "goal");
        if (in.proof != nullptr)
        {
            const std::vector<bool> verdicts = proofVerdicts(s, *in.proof);
            const std::size_t count = verdicts.size();
            const std::size_t shown = std::min(maxProofFrames, count);
            for (std::size_t f = 0; f < shown; ++f)
            {
                const std::size_t k = f * count / shown;
                const Eigen::VectorXd q = in.proof->toConfiguration(in.proof->points.data() + k * in.proof->dimension);
                out << ',';
                frame(out, s, q.data(),
                      "proof point " + std::to_string(k + 1) + " of " + std::to_string(count) + ": " +
                          (verdicts[k] ? "in collision" : "FREE"));
            }
        }
        out << "]}";
        return out.str();
    }

    void writeViewer(const PictureInput &in, const std::string &threeJsFile, const std::string &file)
    {
        if (in.scene == nullptr)
            throw RenderError(file + ": no scene to show");
        std::ifstream three(threeJsFile, std::ios::binary);
        if (!three)
            throw RenderError(threeJsFile + ": cannot read three.js (the viewer's vendored copy; run "
                                            "scripts/install-deps and rebuild)");
        const std::string threeSource((std::istreambuf_iterator<char>(three)), std::istreambuf_iterator<char>());
        std::ofstream out(file, std::ios::binary);
        if (!out)
            throw RenderError(file + ": cannot create the viewer");
        out << viewerPageHead(in.scene->name) << "<script>\n"
            << threeSource << "\n</script>\n<script>\nconst VIEWER_DATA = " << viewerJson(in) << ";\n</script>\n"
            << viewerPageScript() << viewerPageTail();
        out.close();
        if (!out)
            throw RenderError(file + ": cannot write the viewer");
    }
}  // namespace ompl_infeas::render
