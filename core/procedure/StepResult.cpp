#include "procedure/StepResult.h"

#include "store/Database.h"
#include "store/ResultRepository.h"

namespace imulab::procedure {

std::optional<qint64> storeStepResult(const store::Connection &db, store::Result &result,
                                      const std::optional<Supersedes> &supersedes, QString *error)
{
    const store::ResultRepository results(db, store::defaultActor());
    if (supersedes && supersedes->resultId > 0)
        return results.correct(supersedes->resultId, result, supersedes->reason, error);
    return results.add(result, error);
}

} // namespace imulab::procedure
