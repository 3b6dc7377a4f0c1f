// cli.h - what the spoonful-cli subcommands share: exit codes, argument parsing, output.
#ifndef SPOONFUL_CLI_H
#define SPOONFUL_CLI_H

#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>
#include <QTextStream>

namespace spoonful {
namespace cli {

// Exit codes, documented in docs/cli.md; scripts may rely on them.
enum Exit {
    Ok = 0,
    No = 1,           // the answer is no: no match, unreachable, a path that fails its check
    Usage = 2,        // bad arguments, or a file that does not parse
    LinkFailed = 3,   // could not reach the robot, or lost it
    Incompatible = 4, // the robot speaks another protocol version
    Refused = 5,      // the robot answered error:N (or stopped what the command started)
    Timeout = 6,      // the robot did not answer, or a wait ran out
    Interrupted = 130,// Ctrl-C (SIGINT) or SIGTERM; a moving arm was sent STOP first
};

struct Context {
    QString command;   // the subcommand, for messages
    QStringList args;  // after the subcommand name
    bool json = false; // --json given
    QTextStream out{stdout};
    QTextStream err{stderr};
};

// Prints a JSON object on one line (for --json).
void printJson(Context &c, const QJsonObject &o);
// Reports a failure: on stderr as "spoonful-cli CMD: message", or with --json as
// {"error": message, "exit": code} on stdout. Returns code.
int fail(Context &c, int code, const QString &message);

// Parses c.args with p (adding --help and --json); on --help prints and returns Ok, on error
// prints the message and returns Usage; returns -1 when the caller should go on.
// Negative numbers ("-5", "-2.5") are taken as arguments, not as options.
int parse(Context &c, QCommandLineParser &p, const QString &summary);
// Positional arguments and option values of a parser that went through parse().
QStringList positionals(const QCommandLineParser &p);
QString optionValue(const QCommandLineParser &p, const QString &name);

// A finite number from text ("12", "-3.5"); false on anything else.
bool toNumber(const QString &text, double &out);
// Fixed decimals without a "-0.000".
QString fixed(double v, int decimals);

int runMatch(Context &c);
int runFk(Context &c);
int runIk(Context &c);
bool isRobotCommand(const QString &command);
int runRobot(Context &c); // status, jog, teach, ... (cmd_robot.cpp)

} // namespace cli
} // namespace spoonful

#endif
