// Helper process of tst_postgrestestserver (not a test): starts a PostgresTestServer, prints
// "postmaster <pid> root <folder>" and waits to be killed, so the test can check that a test
// killed with its server running does not leave the server behind.

#include "tests/storage/PostgresTestServer.h"

#include <QString>
#include <chrono>
#include <cstdio>
#include <thread>

int main()
{
    sare::storage::test::PostgresTestServer server;
    QString error;
    if (!server.start(&error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    std::printf("postmaster %lld root %s\n", static_cast<long long>(server.postmasterPid()),
                qPrintable(server.rootDir()));
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::seconds(120)); // ends by itself if nobody kills it
    return 0;
}
