#include "server/daemon/perception_handler.h"

#include "engine/query/parser.h"
#include "server/daemon/continuous_loop.h"

namespace sherlock {

void PerceptionHandler::Handle(const IncomingQuery& query, AnswerSink& sink) {
  auto parsed = query::Parse(query.text);
  if (!parsed.ok()) {
    sink.Finish(parsed.status());
    return;
  }
  if (loop_.latest() == nullptr) {
    sink.Finish(
        Unavailable("no frame has been analysed yet; the source is " + loop_.stats().source_state));
    return;
  }
  sink.Finish(Unimplemented("answering needs the matcher and the belief state, not yet wired in"));
}

}  // namespace sherlock
