// --tts espeak: a Robot that also speaks every utterance through espeak-ng
// (run without a shell, the text as one argument) and waits for it to finish,
// so the robot does not hear itself. Everything else goes to the robot inside.
#ifndef GDA_SERVER_BRIDGE_ESPEAK_ROBOT_H_
#define GDA_SERVER_BRIDGE_ESPEAK_ROBOT_H_

#include <string>

#include "server/bridge/links.h"

namespace gda::bridge {

class EspeakRobot : public Robot {
 public:
  EspeakRobot(Robot& inner, std::string program = "espeak-ng") : inner_(inner), program_(std::move(program)) {}
  void Say(const std::string& text) override;
  std::optional<RobotEvent> Listen(Millis timeout) override { return inner_.Listen(timeout); }
  std::vector<int> TableObjects() override { return inner_.TableObjects(); }
  StepOutcome Execute(const Step& step, const RoomPoses& poses) override { return inner_.Execute(step, poses); }

 private:
  Robot& inner_;
  std::string program_;
};

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_ESPEAK_ROBOT_H_
