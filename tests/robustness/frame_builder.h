#pragma once
// Hand-built protocol v1 frames for the robustness tests and the fuzz seed corpus: valid
// messages and deliberately broken ones (NaN, unknown or duplicate ids, counts beyond the
// payload, wrong versions), which the real encoders refuse to produce. Also reads the
// viewer's replies. The only test code that sees protobuf types (privately).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nb::harness {

// A GraphDiff, field by field (see proto/nubuck/v1/graph.proto).
struct GraphDiffSpec {
    std::uint32_t mesh = 1;
    std::uint64_t owner = 0;
    bool reset = false;
    std::uint32_t update = 0;
    bool moreFollows = false;
    std::vector<std::uint32_t> removedFaces, removedEdges, removedVertices;
    std::uint32_t firstVertexId = 0;
    std::vector<std::uint32_t> vertexIds;
    std::vector<double> positions;
    std::vector<std::string> exact;  // rationals, three per vertex
    std::uint32_t firstEdgeId = 0;
    std::vector<std::uint32_t> edgeIds;
    std::vector<std::uint32_t> edgeEndpoints;
    std::uint32_t firstFaceId = 0;
    std::vector<std::uint32_t> faceIds;
    std::uint32_t uniformSize = 0;
    std::vector<std::uint32_t> faceSizes;
    std::vector<std::uint32_t> faceVertexIds;
    std::uint32_t firstImplicitEdgeId = 0;
    std::vector<std::uint32_t> movedIds;
    std::vector<double> movedPositions;
    std::uint32_t colorKind = 0;  // 0: no colour attribute
    std::vector<std::uint32_t> colorIds;
    std::vector<std::uint32_t> colorRgba;
    std::uint32_t sizeKind = 0;  // 0: no size attribute
    std::vector<std::uint32_t> sizeIds;
    std::vector<float> sizeValues;
    std::uint32_t labelKind = 0;  // 0: no label attribute
    std::vector<std::uint32_t> labelIds;
    std::vector<std::string> labels;
};

// Every builder returns one serialized Envelope with the given session and seq.
std::string helloFrame(std::uint64_t seq, std::uint64_t clientInstance, const std::string& name,
                       std::uint32_t protocolMajor = 1, bool resync = false);
std::string heartbeatFrame(std::uint32_t session, std::uint64_t seq);
std::string goodbyeFrame(std::uint32_t session, std::uint64_t seq);
std::string createMeshFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh,
                            const std::string& name);
std::string createTextFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t text,
                            const std::string& content, double size);
// Opacity and world scale are written as given (NaN, negative, ... included).
std::string setMeshPropertiesFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh,
                                   std::optional<float> opacity, std::optional<double> uniformScale,
                                   std::optional<std::uint32_t> renderMode);
std::string destroyMeshFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh);
std::string applyTransformationFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh);
std::string graphDiffFrame(std::uint32_t session, std::uint64_t seq, const GraphDiffSpec& diff);
std::string logFrame(std::uint32_t session, std::uint64_t seq, const std::string& text);
std::string registerOperatorFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t op,
                                  const std::string& label);
enum class QueryKind { Sync, WorldHash, Snapshot, Selection, Camera };
std::string queryFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t query,
                       QueryKind kind);

// What the viewer answered, as far as the tests care.
struct Reply {
    enum class Kind { Welcome, Refused, Error, QueryReply, Heartbeat, Event, Other, Unparseable };
    Kind kind = Kind::Unparseable;
    std::uint32_t session = 0;    // Welcome
    std::uint32_t errorCode = 0;  // Error: nubuck.v1.ErrorCode
    std::uint64_t offendingSeq = 0;
    std::string text;         // Error.message, Refused.reason, QueryReply.error
    std::uint32_t query = 0;  // QueryReply
    std::optional<std::uint64_t> worldHash;
};
Reply parseReply(const std::string& frame);

}  // namespace nb::harness
