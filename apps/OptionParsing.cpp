#include "OptionParsing.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace nbv_apps
{
void requireValueNotOption(const std::string &option, const std::string &text)
{
    if (text.rfind("--", 0) == 0)
        throw std::invalid_argument(option + " needs a value, got the option '" + text + "'");
}

double parseNumber(const std::string &option, const std::string &text)
{
    // Decimal notation only: std::stod also reads hexadecimal ("0x10" is 16), "inf" and leading blanks.
    const bool decimal = !text.empty() && text.find_first_not_of("+-.0123456789eE") == std::string::npos &&
                         text.find_first_of("0123456789") != std::string::npos;
    std::size_t used = 0;
    double value = 0.0;
    try
    {
        value = decimal ? std::stod(text, &used) : 0.0;
    }
    catch (const std::exception &)
    {
        used = 0;
    }
    if (!decimal || used != text.size() || !std::isfinite(value))
        throw std::invalid_argument(option + " expects a number, got '" + text + "'");
    return value;
}

unsigned int parseCount(const std::string &option, const std::string &text, unsigned int minimum)
{
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    const double value = digits && text.size() <= 10 ? std::stod(text) : -1.0;
    if (value < minimum || value > 4294967295.0)
        throw std::invalid_argument(option + " expects a whole number of at least " + std::to_string(minimum) +
                                    ", got '" + text + "'");
    return static_cast<unsigned int>(value);
}

std::vector<std::string> splitList(const std::string &text)
{
    std::vector<std::string> items;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty())
            items.push_back(item);
    return items;
}

void requireWritableDirectory(const std::string &option, const std::string &directory)
{
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
        throw std::invalid_argument(option + " '" + directory + "': cannot create the directory: " + error.message());
    const std::filesystem::path probe = std::filesystem::path(directory) / ".nbv_write_probe";
    if (!std::ofstream(probe))
        throw std::invalid_argument(option + " '" + directory + "': cannot write files there");
    std::filesystem::remove(probe, error);
}

std::vector<double> parseNumbers(const std::string &option, const std::string &text)
{
    std::vector<double> values;
    for (const std::string &item : splitList(text))
        values.push_back(parseNumber(option, item));
    return values;
}

nbv::Pose2 parsePose(const std::string &option, const std::string &text)
{
    const std::vector<double> pose = parseNumbers(option, text);
    if (pose.size() != 3)
        throw std::invalid_argument(option + " expects X,Y,YAW, got '" + text + "'");
    // OMPL asserts on a heading outside [-pi, pi): 3.2 rad and pi itself are headings all the same.
    return nbv::Pose2{pose[0], pose[1], nbv::wrapYaw(pose[2])};
}

double parsePositive(const std::string &option, const std::string &text)
{
    const double value = parseNumber(option, text);
    if (!(value > 0.0))
        throw std::invalid_argument(option + " must be positive, got '" + text + "'");
    return value;
}

nbv::CoverageThresholds parseThresholds(const std::string &option, const std::string &text)
{
    std::vector<std::string> items = splitList(text);
    std::size_t percent = 0;
    for (std::string &item : items)
        if (!item.empty() && item.back() == '%')
        {
            item.pop_back();
            ++percent;
        }
    if (items.empty() || (percent != 0 && percent != items.size()))
        throw std::invalid_argument(option + " expects A,B,... (m^2) or A%,B%,... (percent), got '" + text + "'");
    std::vector<double> values;
    values.reserve(items.size());
    for (const std::string &item : items)
        values.push_back(parsePositive(option, item));
    if (percent == 0)
        return nbv::CoverageThresholds::squareMetres(values);
    for (double value : values)
        if (value > 100.0)
            throw std::invalid_argument(option + " percentages must not exceed 100, got '" + text + "'");
    return nbv::CoverageThresholds::percent(values);
}

nbv::HeightBand parseHeightBand(const std::string &option, const std::string &text)
{
    const std::vector<double> heights = parseNumbers(option, text);
    if (heights.size() != 2 || !(heights[0] < heights[1]))
        throw std::invalid_argument(option + " expects MIN,MAX with MIN below MAX, got '" + text + "'");
    return nbv::HeightBand{heights[0], heights[1]};
}

double parseNonNegative(const std::string &option, const std::string &text)
{
    const double value = parseNumber(option, text);
    if (value < 0.0)
        throw std::invalid_argument(option + " must not be negative, got '" + text + "'");
    return value;
}

std::string UsageFormatter::make_option_opts(const CLI::Option *option) const
{
    return option->get_type_size() == 0 ? "" : " " + option->get_type_name();
}

std::string UsageFormatter::make_option_desc(const CLI::Option *option) const
{
    const std::string &default_text = option->get_default_str();
    return option->get_description() + (default_text.empty() ? "" : "; default " + default_text);
}

std::unique_ptr<CLI::App> makeCommandLine(const std::string &name, const std::string &description)
{
    auto app = std::make_unique<CLI::App>(description, name);
    app->formatter(std::make_shared<UsageFormatter>());
    app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app->set_help_flag("-h,--help", "this text");
    app->allow_extras();
    return app;
}

CommandLineRequest parseCommandLine(CLI::App &app, int argc, const char *const *argv)
{
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &)
    {
        return CommandLineRequest::Help;
    }
    catch (const CLI::ParseError &error)
    {
        throw std::invalid_argument(error.what());
    }
    const std::vector<std::string> extras = app.remaining();
    if (extras.empty())
        return CommandLineRequest::Run;
    const std::string &extra = extras.front();
    if (extra.size() > 1 && extra[0] == '-')
        throw std::invalid_argument("unknown option '" + extra.substr(0, extra.find('=')) + "' (see --help)");
    throw std::invalid_argument("unexpected argument '" + extra + "' (see --help)");
}

bool parseOrPrintHelp(CLI::App &app, int argc, const char *const *argv)
{
    if (parseCommandLine(app, argc, argv) == CommandLineRequest::Run)
        return true;
    std::cout << app.help();
    return false;
}

std::string defaultText(const std::vector<std::string> &items)
{
    std::string text;
    for (const std::string &item : items)
        text += (text.empty() ? "" : ",") + item;
    return text;
}

CLI::Option *addRepeatableOption(CLI::App &app, const std::string &name, const std::string &value_name,
                                 std::function<void(const std::string &)> take, const std::string &description)
{
    return app
        .add_option_function<std::vector<std::string>>(
            name,
            [take = std::move(take), name](const std::vector<std::string> &texts)
            {
                for (const std::string &text : texts)
                {
                    requireValueNotOption(name, text);
                    take(text);
                }
            },
            description)
        ->type_name(value_name)
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

namespace
{
/// Adds the option `name`, shown as `name MODE`, whose text `named(text)` turns into `target`'s value; a name it does
/// not know is refused with the option's name in front of its message.
template <typename Target, typename Named>
CLI::Option *addNamedOption(CLI::App &app, const std::string &name, Target &target, Named named,
                            const std::string &description)
{
    return app
        .add_option_function<std::string>(
            name,
            [&target, named, name](const std::string &text)
            {
                requireValueNotOption(name, text);
                try
                {
                    target = named(text);
                }
                catch (const std::invalid_argument &error)
                {
                    throw std::invalid_argument(name + ": " + error.what());
                }
            },
            description)
        ->type_name("MODE");
}

}  // namespace

void requireTeamOptionsFit(const nbv::EpisodeOverrides &episode)
{
    const std::size_t starts = episode.start ? episode.teammate_starts.size() + 1 : 0;
    if (starts > episode.robots)
        throw std::invalid_argument("--start is given " + std::to_string(starts) + " times for a team of " +
                                    std::to_string(episode.robots) + (episode.robots == 1 ? " robot" : " robots") +
                                    " (--robots): once per robot at most");
    if (episode.comm_range_m > 0.0 && episode.robots == 1)
        throw std::invalid_argument("--comm-range is for a team: give --robots 2 or more (one robot has its own map)");
}

void addEpisodeOptions(CLI::App &app, nbv::EpisodeOverrides &episode, const EpisodeOptionHelp &help)
{
    addRepeatableOption(
        app, "--start", "X,Y,YAW",
        [&episode](const std::string &text)
        {
            const nbv::Pose2 start = parsePose("--start", text);
            if (episode.start)
                episode.teammate_starts.push_back(start);
            else
                episode.start = start;
        },
        "start pose (m, m, rad)" + help.start +
            "; with --robots, once per robot (the first robot's first), those not "
            "given drawn 1 m apart near the first");
    addOption(
        app, "--robots", "N", episode.robots,
        [](const std::string &option, const std::string &text)
        {
            // A whole number too large for a count is too many robots, not too few.
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            const unsigned int robots =
                digits && text.size() > 9 ? std::numeric_limits<unsigned int>::max() : parseCount(option, text, 1);
            if (robots > nbv::kMaxTeamSize)
                throw std::invalid_argument(option + " expects at most " + std::to_string(nbv::kMaxTeamSize) +
                                            " robots, got " + text);
            return robots;
        },
        "robots in the team, at most 64 (sharing one map unless --comm-range); robots 1, 2, ... start at the "
        "map's start_poses when the first starts at the map's start");
    addNamedOption(app, "--coordination", episode.coordination, nbv::teamCoordinationNamed,
                   "how a team shares the work: reduce_utility (each planner values views near a teammate's goal less, "
                   "Burgard et al. 2005), assignment (the robots are assigned to frontier clusters with the least sum "
                   "of path lengths, and each planner values views near its teammates' clusters less) or none (each "
                   "robot on its own, explore_lite's way)")
        ->default_str("reduce_utility");
    addOption(app, "--comm-range", "M", episode.comm_range_m, parseNonNegative,
              "how far the robots of a team talk: each builds its own map and plans on it, and two within M metres "
              "of each other (through walls) merge their maps and hear each other's goals (under 0.5 m, the "
              "closest two robots come, it never joins them); 0 shares one map");
    addOption(app, "--time-limit", "S", episode.time_limit_s, parsePositive, "simulated seconds" + help.time_limit);
    addOption(app, "--thresholds", "A,B,...|A%,B%,...", episode.thresholds, parseThresholds,
              "coverage thresholds in m^2, or in % of the observable area" + help.thresholds);
    app.add_flag("--exact", episode.exact,
                 "exact sensing and motion from the exact start, as before version 0.3: no range noise, dropouts, "
                 "wheel slip or start jitter (default: the Hokuyo UST-05LX's errors and wheel slip, seeded)");
    addOption(app, "--replan-period", "S", episode.replan_period_s, parseNonNegative,
              "decisions on the move: while the robot drives, the planner is asked again every S simulated seconds "
              "and at once when the goal's frontier has been seen; 0 asks only at the goal, the paper's loop");
    addNamedOption(
        app, "--localization", episode.localization, nbv::localizationModeNamed,
        "where the robot believes it is, and so builds its map and navigates from: exact (its true pose), "
        "odometry (wheel odometry whose error grows with the distance driven) or scan-matching (the odometry "
        "corrected by matching each scan to the returns of its earlier ones); collisions are with the true pose")
        ->default_str("exact");
}

}  // namespace nbv_apps
