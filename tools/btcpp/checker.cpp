// mmf-btcpp-check: loads an exported BT.CPP v4 file into the real BehaviorTree.CPP and replays py_trees traces.
//
//   mmf-btcpp-check --version
//   mmf-btcpp-check FILE.xml               create every <BehaviorTree>; print "tree\tID\tNODES\tLEAVES" each
//   mmf-btcpp-check FILE.xml TRACE.tsv     tick trees with leaves that replay a recorded trace
//
// Every node the file's <TreeNodesModel> declares is registered with the ports it declares, so BT.CPP itself
// checks the XML against the model (unknown ports, child counts, SubTree models). Leaves (Action, Condition)
// replay the statuses their py_trees counterparts returned; the two decorators mmframework exports as custom
// nodes (RunningIsFailure, OneShot) get py_trees' semantics here; everything else is BT.CPP's own built-in.
//
// TRACE.tsv, tab-separated, one run after another:
//   run   TREE_ID
//   leaf  INDEX  REGISTRATION_ID  STATUSES       (leaf INDEX in depth-first order, SubTrees expanded;
//   end                                           STATUSES a string of S, F, R: SUCCESS, FAILURE, RUNNING)
// Output for each run: "run\tTREE_ID", then "tick\tINDEX\tID\tNAME\tSTATUS" per leaf tick in tick order, then
// "status\tFINAL" (RUNNING when the tree still ran after the tick limit). A leaf ticked more often than its
// trace says answers FAILURE and is printed with status EXHAUSTED. A tree is created once and kept for every
// run of its ID, as the executor keeps its trees. Errors go to stderr with exit code 2.
#include <behaviortree_cpp/bt_factory.h>
#include <tinyxml2.h>

#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

constexpr int kCheckerVersion = 1;
constexpr int kMaxTicks = 100000;

struct Replay
{
  int index = -1;
  std::deque<BT::NodeStatus> statuses;
};

// Leaf ticks of the current run, in order.
std::vector<std::string> g_ticks;

const char* statusName(BT::NodeStatus status)
{
  switch(status)
  {
    case BT::NodeStatus::SUCCESS:
      return "SUCCESS";
    case BT::NodeStatus::FAILURE:
      return "FAILURE";
    case BT::NodeStatus::RUNNING:
      return "RUNNING";
    case BT::NodeStatus::SKIPPED:
      return "SKIPPED";
    default:
      return "IDLE";
  }
}

BT::NodeStatus replayTick(BT::TreeNode& node, Replay& replay)
{
  std::ostringstream line;
  line << "tick\t" << replay.index << '\t' << node.registrationName() << '\t' << node.name() << '\t';
  if(replay.statuses.empty())
  {
    line << "EXHAUSTED";
    g_ticks.push_back(line.str());
    return BT::NodeStatus::FAILURE;
  }
  const BT::NodeStatus status = replay.statuses.front();
  replay.statuses.pop_front();
  line << statusName(status);
  g_ticks.push_back(line.str());
  return status;
}

class ReplayAction : public BT::ActionNodeBase
{
public:
  ReplayAction(const std::string& name, const BT::NodeConfig& config) : BT::ActionNodeBase(name, config)
  {}
  Replay replay;
  void halt() override
  {
    resetStatus();
  }

protected:
  BT::NodeStatus tick() override
  {
    return replayTick(*this, replay);
  }
};

class ReplayCondition : public BT::ConditionNode
{
public:
  ReplayCondition(const std::string& name, const BT::NodeConfig& config) : BT::ConditionNode(name, config)
  {}
  Replay replay;

protected:
  BT::NodeStatus tick() override
  {
    const BT::NodeStatus status = replayTick(*this, replay);
    if(status == BT::NodeStatus::RUNNING)
    {
      throw BT::RuntimeError("condition '", name(), "' replays RUNNING: conditions cannot run");
    }
    return status;
  }
};

// py_trees' RunningIsFailure: a RUNNING child is stopped and the decorator fails.
class RunningIsFailure : public BT::DecoratorNode
{
public:
  RunningIsFailure(const std::string& name, const BT::NodeConfig& config) : BT::DecoratorNode(name, config)
  {}

protected:
  BT::NodeStatus tick() override
  {
    setStatus(BT::NodeStatus::RUNNING);
    const BT::NodeStatus status = child_node_->executeTick();
    if(status == BT::NodeStatus::RUNNING)
    {
      haltChild();
      return BT::NodeStatus::FAILURE;
    }
    resetChild();
    return status;
  }
};

// py_trees' OneShot(ON_SUCCESSFUL_COMPLETION): once the child succeeded, SUCCESS without ticking it again.
class OneShot : public BT::DecoratorNode
{
public:
  OneShot(const std::string& name, const BT::NodeConfig& config) : BT::DecoratorNode(name, config)
  {}

protected:
  BT::NodeStatus tick() override
  {
    if(done_)
    {
      return BT::NodeStatus::SUCCESS;
    }
    setStatus(BT::NodeStatus::RUNNING);
    const BT::NodeStatus status = child_node_->executeTick();
    if(status == BT::NodeStatus::SUCCESS)
    {
      done_ = true;
    }
    if(status != BT::NodeStatus::RUNNING)
    {
      resetChild();
    }
    return status;
  }

private:
  bool done_ = false;
};

[[noreturn]] void fail(const std::string& message)
{
  throw std::runtime_error(message);
}

BT::PortsList declaredPorts(const tinyxml2::XMLElement* model)
{
  BT::PortsList ports;
  const std::pair<const char*, BT::PortDirection> kinds[] = { { "input_port", BT::PortDirection::INPUT },
                                                              { "output_port", BT::PortDirection::OUTPUT },
                                                              { "inout_port", BT::PortDirection::INOUT } };
  for(const auto& [tag, direction] : kinds)
  {
    for(auto port = model->FirstChildElement(tag); port != nullptr; port = port->NextSiblingElement(tag))
    {
      const char* name = port->Attribute("name");
      if(name == nullptr)
      {
        fail("line " + std::to_string(port->GetLineNum()) + ": <" + tag + "> without a name");
      }
      BT::PortInfo info(direction);
      if(const char* value = port->Attribute("default"))
      {
        info.setDefaultValue(std::string(value));
      }
      if(const char* text = port->GetText())
      {
        info.setDescription(text);
      }
      ports.insert({ name, info });
    }
  }
  return ports;
}

// Registers every Action, Condition and Decorator of the file's <TreeNodesModel> (SubTree models are BT.CPP's).
void registerModel(BT::BehaviorTreeFactory& factory, const std::string& path)
{
  tinyxml2::XMLDocument doc;
  if(doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
  {
    fail(path + ": " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* models = root != nullptr ? root->FirstChildElement("TreeNodesModel") : nullptr;
  if(models == nullptr)
  {
    fail(path + ": no <TreeNodesModel>");
  }
  for(auto model = models->FirstChildElement(); model != nullptr; model = model->NextSiblingElement())
  {
    const std::string kind = model->Name();
    const char* id_attr = model->Attribute("ID");
    if(kind == "SubTree")
    {
      continue;
    }
    if(id_attr == nullptr)
    {
      fail(path + ":" + std::to_string(model->GetLineNum()) + ": <" + kind + "> without ID");
    }
    const std::string id = id_attr;
    if(factory.builtinNodes().count(id) != 0)
    {
      fail(path + ":" + std::to_string(model->GetLineNum()) + ": the model declares the built-in " + id);
    }
    BT::TreeNodeManifest manifest;
    manifest.registration_ID = id;
    manifest.ports = declaredPorts(model);
    if(kind == "Action")
    {
      manifest.type = BT::NodeType::ACTION;
      factory.registerBuilder(manifest, [](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<ReplayAction>(name, config);
      });
    }
    else if(kind == "Condition")
    {
      manifest.type = BT::NodeType::CONDITION;
      factory.registerBuilder(manifest, [](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<ReplayCondition>(name, config);
      });
    }
    else if(kind == "Decorator" && id == "RunningIsFailure")
    {
      manifest.type = BT::NodeType::DECORATOR;
      factory.registerBuilder(manifest, [](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<RunningIsFailure>(name, config);
      });
    }
    else if(kind == "Decorator" && id == "OneShot")
    {
      manifest.type = BT::NodeType::DECORATOR;
      factory.registerBuilder(manifest, [](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<OneShot>(name, config);
      });
    }
    else
    {
      fail(path + ":" + std::to_string(model->GetLineNum()) + ": no implementation of the custom " + kind + " " +
           id);
    }
  }
}

// The leaves of a created tree in depth-first order (SubTree nodes are decorators: their subtree comes inline).
std::vector<BT::TreeNode*> leavesOf(BT::Tree& tree)
{
  std::vector<BT::TreeNode*> leaves;
  BT::applyRecursiveVisitor(tree.rootNode(), [&leaves](BT::TreeNode* node) {
    if(node->type() == BT::NodeType::ACTION || node->type() == BT::NodeType::CONDITION)
    {
      leaves.push_back(node);
    }
  });
  return leaves;
}

Replay* replayOf(BT::TreeNode* node)
{
  if(auto action = dynamic_cast<ReplayAction*>(node))
  {
    return &action->replay;
  }
  if(auto condition = dynamic_cast<ReplayCondition*>(node))
  {
    return &condition->replay;
  }
  return nullptr;
}

struct Run
{
  std::string tree_id;
  std::map<int, std::pair<std::string, std::string>> leaves;  // index -> (registration ID, statuses)
};

std::vector<std::string> splitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while(std::getline(stream, field, '\t'))
  {
    fields.push_back(field);
  }
  return fields;
}

std::vector<Run> readTrace(const std::string& path)
{
  std::ifstream in(path);
  if(!in)
  {
    fail("cannot read " + path);
  }
  std::vector<Run> runs;
  std::string line;
  int number = 0;
  bool open = false;
  while(std::getline(in, line))
  {
    number++;
    if(line.empty())
    {
      continue;
    }
    const auto fields = splitTabs(line);
    const std::string where = path + ":" + std::to_string(number);
    if(fields[0] == "run" && fields.size() == 2 && !open)
    {
      runs.push_back({ fields[1], {} });
      open = true;
    }
    else if(fields[0] == "leaf" && open && (fields.size() == 3 || fields.size() == 4))
    {
      runs.back().leaves[std::stoi(fields[1])] = { fields[2], fields.size() == 4 ? fields[3] : "" };
    }
    else if(fields[0] == "end" && open)
    {
      open = false;
    }
    else
    {
      fail(where + ": unexpected line '" + line + "'");
    }
  }
  if(open)
  {
    fail(path + ": the last run has no 'end'");
  }
  return runs;
}

BT::NodeStatus statusOf(char letter, const std::string& where)
{
  switch(letter)
  {
    case 'S':
      return BT::NodeStatus::SUCCESS;
    case 'F':
      return BT::NodeStatus::FAILURE;
    case 'R':
      return BT::NodeStatus::RUNNING;
    default:
      fail(where + ": status letter '" + std::string(1, letter) + "' is not S, F or R");
  }
}

// Trees are created once and kept, as mmframework's executor keeps its trees for the mission (a OneShot
// that succeeded stays done); each run starts from a halted tree.
std::map<std::string, std::unique_ptr<BT::Tree>> g_trees;

void replay(BT::BehaviorTreeFactory& factory, const Run& run)
{
  auto& kept = g_trees[run.tree_id];
  if(!kept)
  {
    kept = std::make_unique<BT::Tree>(factory.createTree(run.tree_id));
  }
  BT::Tree& tree = *kept;
  const auto leaves = leavesOf(tree);
  for(const auto& [index, leaf] : run.leaves)
  {
    const std::string where = "run '" + run.tree_id + "', leaf " + std::to_string(index);
    if(index < 0 || index >= int(leaves.size()))
    {
      fail(where + ": the tree has " + std::to_string(leaves.size()) + " leaves");
    }
    if(leaves[index]->registrationName() != leaf.first)
    {
      fail(where + ": the trace names " + leaf.first + ", the tree has " + leaves[index]->registrationName());
    }
  }
  for(size_t i = 0; i < leaves.size(); i++)
  {
    Replay* state = replayOf(leaves[i]);
    if(state == nullptr)
    {
      fail("run '" + run.tree_id + "': leaf " + std::to_string(i) + " (" + leaves[i]->registrationName() +
           ") is a built-in BT.CPP leaf; exported trees have none");
    }
    state->index = int(i);
    state->statuses.clear();
    auto found = run.leaves.find(int(i));
    if(found != run.leaves.end())
    {
      for(char letter : found->second.second)
      {
        state->statuses.push_back(statusOf(letter, "run '" + run.tree_id + "'"));
      }
    }
  }
  g_ticks.clear();
  BT::NodeStatus status = BT::NodeStatus::RUNNING;
  for(int tick = 0; tick < kMaxTicks && status == BT::NodeStatus::RUNNING; tick++)
  {
    status = tree.tickExactlyOnce();
  }
  tree.haltTree();
  std::cout << "run\t" << run.tree_id << '\n';
  for(const auto& line : g_ticks)
  {
    std::cout << line << '\n';
  }
  std::cout << "status\t" << statusName(status) << '\n';
}

}  // namespace

int main(int argc, char** argv)
{
  if(argc == 2 && std::string(argv[1]) == "--version")
  {
    std::cout << "mmf-btcpp-check " << kCheckerVersion << " (BehaviorTree.CPP " << BT::LibraryVersionString()
              << ")\n";
    return 0;
  }
  if(argc != 2 && argc != 3)
  {
    std::cerr << "usage: mmf-btcpp-check FILE.xml [TRACE.tsv] | --version\n";
    return 2;
  }
  BT::BehaviorTreeFactory factory;
  try
  {
    registerModel(factory, argv[1]);
    factory.registerBehaviorTreeFromFile(argv[1]);
    if(argc == 2)
    {
      for(const auto& id : factory.registeredBehaviorTrees())
      {
        BT::Tree tree = factory.createTree(id);
        size_t nodes = 0;
        BT::applyRecursiveVisitor(tree.rootNode(), [&nodes](BT::TreeNode*) { nodes++; });
        std::cout << "tree\t" << id << '\t' << nodes << '\t' << leavesOf(tree).size() << '\n';
      }
      return 0;
    }
    for(const auto& run : readTrace(argv[2]))
    {
      replay(factory, run);
    }
    g_trees.clear();  // before the factory they were made by
  }
  catch(const std::exception& exc)
  {
    g_trees.clear();
    std::cerr << "error: " << exc.what() << '\n';
    return 2;
  }
  return 0;
}
