#ifndef OMPL_INFEAS_SCENE_YAML_FIELDS_H
#define OMPL_INFEAS_SCENE_YAML_FIELDS_H

// Reading typed fields from yaml-cpp nodes with errors that name the file, the field path, its
// line and column, and what was expected. Internal to the scene loader.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <system_error>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::scene::detail
{
    /// True when \e path names a regular file. Never throws: a name too long for the file
    /// system, or one that cannot be looked up, is simply not a file we can read.
    inline bool isFile(const std::string &path)
    {
        std::error_code ignored;
        return std::filesystem::is_regular_file(path, ignored);
    }

    class YamlFields
    {
    public:
        explicit YamlFields(std::string file) : file_(std::move(file))
        {
        }

        const std::string &file() const
        {
            return file_;
        }

        /// \brief "file:line:column" of a node (yaml-cpp counts from 0; we print from 1).
        std::string where(const YAML::Node &node) const
        {
            const YAML::Mark m = node.Mark();
            if (m.line < 0)
                return file_;
            return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
        }

        [[noreturn]] void fail(const YAML::Node &node, const std::string &field, const std::string &expected) const
        {
            throw SceneError(where(node) + ": field '" + field + "': " + expected);
        }

        YAML::Node required(const YAML::Node &map, const std::string &key, const std::string &path) const
        {
            if (!map.IsMap())
                fail(map, path.empty() ? "(top level)" : path, "expected a mapping");
            const YAML::Node child = map[key];
            if (!child)
                fail(map, join(path, key), "is missing");
            return child;
        }

        /// \brief Rejects keys outside \e allowed, so that a misspelt field is an error, not a
        /// silently ignored line.
        void onlyKeys(const YAML::Node &map, std::initializer_list<const char *> allowed, const std::string &path) const
        {
            if (!map.IsMap())
                return;
            for (const auto &entry : map)
            {
                const std::string key = entry.first.Scalar();
                bool known = false;
                std::string list;
                for (const char *a : allowed)
                {
                    known = known || key == a;
                    list += list.empty() ? a : std::string(", ") + a;
                }
                if (!known)
                    fail(entry.first, join(path, key), "unknown field; expected one of " + list);
            }
        }

        static std::string join(const std::string &path, const std::string &key)
        {
            return path.empty() ? key : path + "." + key;
        }

        double number(const YAML::Node &node, const std::string &field) const
        {
            if (!node.IsScalar())
                fail(node, field, "expected a number");
            try
            {
                return node.as<double>();
            }
            catch (const YAML::Exception &)
            {
                fail(node, field, "expected a number, got '" + node.Scalar() + "'");
            }
        }

        std::string text(const YAML::Node &node, const std::string &field) const
        {
            if (!node.IsScalar())
                fail(node, field, "expected a string");
            return node.Scalar();
        }

        /// \brief A list of numbers; \e size < 0 accepts any length.
        std::vector<double> numbers(const YAML::Node &node, const std::string &field, int size = -1) const
        {
            if (!node.IsSequence())
                fail(node, field, size < 0 ? "expected a list of numbers"
                                           : "expected a list of " + std::to_string(size) + " numbers");
            if (size >= 0 && static_cast<int>(node.size()) != size)
                fail(node, field, "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
            std::vector<double> out;
            for (std::size_t i = 0; i < node.size(); ++i)
                out.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
            return out;
        }

    private:
        std::string file_;
    };
}  // namespace ompl_infeas::scene::detail

#endif
