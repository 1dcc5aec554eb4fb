// The dashboard's files, served from a folder made for the test, without a socket.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <static_files.hpp>

#include "temp_folder.hpp"

namespace sot::web {
namespace {

HttpRequest get(const std::string& resource, const std::string& method = "GET") {
  HttpRequest r;
  r.method = method;
  r.resource = resource;
  return r;
}

/// "SIZE-MTIME" in quotes, from stat(2): what docs/protocol.md says the ETag is.
std::string expectedEtag(const std::string& file) {
  struct stat info {};
  EXPECT_EQ(::stat(file.c_str(), &info), 0) << file;
  return "\"" + std::to_string(info.st_size) + "-" + std::to_string(info.st_mtime) + "\"";
}

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    index_ = site_.write("index.html", "<p>hello</p>");
    site_.write("js/app.js", "export const a = 1;\n");
    site_.write("js/index.html", "<p>js</p>");
    site_.write(".hidden", "secret");
    outside_ = secrets_.write("secret.txt", "outside");
    ASSERT_EQ(::symlink(outside_.c_str(), (site_.path() + "/link.txt").c_str()), 0);
    ASSERT_EQ(::symlink(index_.c_str(), (site_.path() + "/home.html").c_str()), 0);
    site_.write("folder/x.txt", "x");
  }

  TempFolder site_, secrets_;
  std::string index_, outside_;
};

TEST_F(StaticFiles, AFileWithItsTypeETagAndCaching) {
  const HttpResponse r = serveStaticFile(site_.path(), get("/"));
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.body, "<p>hello</p>");
  EXPECT_EQ(r.headerValue("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(r.headerValue("Cache-Control"), "no-cache");
  EXPECT_EQ(r.headerValue("ETag"), expectedEtag(index_));
  EXPECT_FALSE(r.refused);
  const HttpResponse js = serveStaticFile(site_.path(), get("/js/app.js?v=3#top"));
  EXPECT_EQ(js.body, "export const a = 1;\n");
  EXPECT_EQ(js.headerValue("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(serveStaticFile(site_.path(), get("/js/")).body, "<p>js</p>");
  EXPECT_EQ(serveStaticFile(site_.path(), get("/home.html")).body, "<p>hello</p>")
      << "a link that stays inside the folder is served";
}

TEST_F(StaticFiles, RevalidationAndHead) {
  HttpRequest again = get("/index.html");
  again.ifNoneMatch = expectedEtag(index_);
  const HttpResponse notModified = serveStaticFile(site_.path(), again);
  EXPECT_EQ(notModified.status, 304);
  EXPECT_TRUE(notModified.body.empty());
  EXPECT_EQ(notModified.headerValue("ETag"), again.ifNoneMatch);
  again.ifNoneMatch = "\"0-0\"";
  EXPECT_EQ(serveStaticFile(site_.path(), again).status, 200);
  const HttpResponse head = serveStaticFile(site_.path(), get("/js/app.js", "HEAD"));
  EXPECT_EQ(head.status, 200);
  EXPECT_TRUE(head.body.empty());
  EXPECT_EQ(head.headerValue("Content-Length"), "20");
  EXPECT_EQ(head.headerValue("Content-Type"), "text/javascript; charset=utf-8");
}

TEST_F(StaticFiles, NothingOutsideTheFolderNorWhatIsNotAFile) {
  for (const char* path : {"/missing.js", "/link.txt", "/.hidden", "/folder", "/../secret.txt",
                           "/%2e%2e/x", "/js/app.js/"}) {
    const HttpResponse r = serveStaticFile(site_.path(), get(path));
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(r.headerValue("Content-Type"), "application/json") << path;
    EXPECT_EQ(r.body, std::string("{\"error\":\"no such file: ") + path + "\"}") << path;
    EXPECT_FALSE(r.refused) << path;
  }
  EXPECT_EQ(serveStaticFile("", get("/")).status, 404) << "no folder, no files";
  const std::string longPath = "/" + std::string(300, 'a');
  EXPECT_EQ(serveStaticFile(site_.path(), get(longPath)).body,
            "{\"error\":\"no such file: " + longPath.substr(0, 200) + "\"}");
}

TEST_F(StaticFiles, InsideRootResolvesLinks) {
  EXPECT_TRUE(insideRoot(site_.path(), index_));
  EXPECT_TRUE(insideRoot(site_.path(), site_.path() + "/home.html"));
  EXPECT_FALSE(insideRoot(site_.path(), site_.path() + "/link.txt"));
  EXPECT_FALSE(insideRoot(site_.path(), site_.path())) << "the folder is not inside itself";
  EXPECT_FALSE(insideRoot(site_.path(), site_.path() + "/missing"));
  EXPECT_FALSE(insideRoot(site_.path() + "/missing", index_));
  // A root reached through a link: both sides are resolved.
  const std::string alias = secrets_.path() + "/site";
  ASSERT_EQ(::symlink(site_.path().c_str(), alias.c_str()), 0);
  EXPECT_TRUE(insideRoot(alias, alias + "/index.html"));
  EXPECT_TRUE(insideRoot(alias, index_));
  // A sibling whose name starts with the root's is not inside it.
  TempFolder parent;
  parent.write("www/a.txt", "a");
  const std::string sibling = parent.write("www2/b.txt", "b");
  EXPECT_FALSE(insideRoot(parent.path() + "/www", sibling));
}

}  // namespace
}  // namespace sot::web
