// The shared validation scenario in ns-3.44, compiled at run time by cppyy
// (tests/peers/ns3/ns3_run.py). Nothing here comes from v2x-emu's code: it restates
// the model of docs/model.md in ns-3's own terms.
//
//  * propagation: v2x-emu's LOS/NLOS mixture (3GPP TR 37.885 urban P_LOS, log-distance
//    with PL(1 m) = 47.85 dB, n = 1.9 / 2.5, log-normal shadowing 2 / 4 dB), drawn per
//    frame and link, as ns-3 calls a loss model once per frame and receiver; optionally
//    followed by ns-3's own NakagamiPropagationLossModel (its defaults);
//  * reception: ns-3 decides which frame a receiver syncs to (ThresholdPreambleDetection-
//    Model: the strongest frame of a 4 us window, if its power reaches the decode
//    sensitivity, at any SINR), when the medium is busy, and half duplex;
//  * decoding: the frame is decoded iff its minimum SINR over the frame reaches the
//    threshold (ThresholdErrorModel, from the powers the channel delivered: see there why
//    not ns-3's own chunk SINR), or ns-3's NistErrorRateModel per chunk;
//  * MAC: ns-3's broadcast DCF (AdhocWifiMac without QoS) at 802.11p timings, with the
//    slot and SIFS of v2x-emu (10 and 32 us).
#include "ns3/core-module.h"
#include "ns3/mobility-module.h"
#include "ns3/network-module.h"
#include "ns3/propagation-module.h"
#include "ns3/wifi-module.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <cstring>
#include <fstream>
#include <vector>

namespace v2xval
{
using namespace ns3;

/// LOS/NLOS log-distance path loss with log-normal shadowing, per frame and link.
class MixtureLoss : public PropagationLossModel
{
  public:
    static TypeId GetTypeId()
    {
        static TypeId tid = TypeId("v2xval::MixtureLoss")
                                .SetParent<PropagationLossModel>()
                                .AddConstructor<MixtureLoss>();
        return tid;
    }

    MixtureLoss()
    {
        m_uniform = CreateObject<UniformRandomVariable>();
        m_normal = CreateObject<NormalRandomVariable>();
    }

  private:
    double DoCalcRxPower(double txPowerDbm,
                         Ptr<MobilityModel> a,
                         Ptr<MobilityModel> b) const override
    {
        double d = std::max(1.0, a->GetDistanceFrom(b));
        double pLos = std::min(1.0, 1.05 * std::exp(-0.0114 * d));
        bool los = m_uniform->GetValue() < pLos;
        double n = los ? 1.9 : 2.5;
        double sigma = los ? 2.0 : 4.0;
        double loss = 47.85 + 10.0 * n * std::log10(d) + sigma * m_normal->GetValue();
        return txPowerDbm - loss;
    }

    int64_t DoAssignStreams(int64_t stream) override
    {
        m_uniform->SetStream(stream);
        m_normal->SetStream(stream + 1);
        return 2;
    }

    Ptr<UniformRandomVariable> m_uniform;
    Ptr<NormalRandomVariable> m_normal;
};

/// Every frame's power at every receiver, as the channel delivers it (the last model of
/// the loss chain: it changes nothing, it writes down).
struct Arrival
{
    int64_t startNs; ///< arrival at the receiver
    int64_t endNs;
    double mw;
};

std::vector<std::deque<Arrival>> g_arrivals; ///< per receiver node
int64_t g_airtimeNs = 0;

class RecordingLoss : public PropagationLossModel
{
  public:
    static TypeId GetTypeId()
    {
        static TypeId tid = TypeId("v2xval::RecordingLoss")
                                .SetParent<PropagationLossModel>()
                                .AddConstructor<RecordingLoss>();
        return tid;
    }

  private:
    double DoCalcRxPower(double rxPowerDbm, Ptr<MobilityModel> a, Ptr<MobilityModel> b) const override
    {
        uint32_t rx = b->GetObject<Node>()->GetId();
        // YansWifiChannel delivers after the propagation delay of the delay model below.
        int64_t start = (Simulator::Now() + Seconds(a->GetDistanceFrom(b) / 299792458.0)).GetNanoSeconds();
        auto& q = g_arrivals[rx];
        while (!q.empty() && q.front().endNs + 1000000 < start)
        {
            q.pop_front();
        }
        q.push_back({start, start + g_airtimeNs, std::pow(10.0, rxPowerDbm / 10.0)});
        return rxPowerDbm;
    }

    int64_t DoAssignStreams(int64_t) override
    {
        return 0;
    }
};

/// The minimum-SINR decider of docs/model.md, computed here from the recorded arrivals:
/// the frame ending now at this receiver is decoded iff its power over the noise plus
/// everything else on air at that receiver reaches the threshold at every instant of
/// the frame. ns-3 still decides everything else: which frame the receiver syncs to
/// (preamble detection), when it is busy, half duplex, the MAC.
///
/// Why not ns-3's own chunk SINR: when a stronger frame arrives within the 4 us
/// preamble-detection window after a weaker one, ns-3.44 switches to it and leaves the
/// weaker one out of its interference (measured: frames decoded at 0 dB SINR under a
/// 5 dB threshold; docs/validation.md). `stockSinr` keeps ns-3's own, to show it.
class ThresholdErrorModel : public ErrorRateModel
{
  public:
    static TypeId GetTypeId()
    {
        static TypeId tid =
            TypeId("v2xval::ThresholdErrorModel")
                .SetParent<ErrorRateModel>()
                .AddConstructor<ThresholdErrorModel>()
                .AddAttribute("ThresholdLinear",
                              "The SINR threshold, as a ratio.",
                              DoubleValue(1.0),
                              MakeDoubleAccessor(&ThresholdErrorModel::m_thresholdLinear),
                              MakeDoubleChecker<double>(0.0))
                .AddAttribute("NoiseMw",
                              "The noise power [mW].",
                              DoubleValue(0.0),
                              MakeDoubleAccessor(&ThresholdErrorModel::m_noiseMw),
                              MakeDoubleChecker<double>(0.0))
                .AddAttribute("StockSinr",
                              "Judge ns-3's own chunk SINR instead.",
                              BooleanValue(false),
                              MakeBooleanAccessor(&ThresholdErrorModel::m_stock),
                              MakeBooleanChecker());
        return tid;
    }

  private:
    double DoGetChunkSuccessRate(WifiMode,
                                 const WifiTxVector&,
                                 double snr,
                                 uint64_t,
                                 uint8_t,
                                 WifiPpduField field,
                                 uint16_t) const override
    {
        if (m_stock)
        {
            return snr >= m_thresholdLinear ? 1.0 : 0.0;
        }
        if (field != WIFI_PPDU_FIELD_DATA)
        {
            return 1.0; // judged over the whole frame at its end
        }
        int64_t now = Simulator::Now().GetNanoSeconds();
        uint32_t rx = Simulator::GetContext();
        if (now != m_decidedAt || rx != m_decidedRx)
        {
            m_decidedAt = now;
            m_decidedRx = rx;
            m_decided = Decide(rx, now);
        }
        return m_decided ? 1.0 : 0.0;
    }

    bool Decide(uint32_t rx, int64_t now) const
    {
        const auto& q = g_arrivals.at(rx);
        const Arrival* f = nullptr;
        for (const auto& a : q)
        {
            if (std::llabs(a.endNs - now) <= 2 && (!f || std::llabs(a.endNs - now) < std::llabs(f->endNs - now)))
            {
                f = &a;
            }
        }
        NS_ABORT_MSG_IF(!f, "no recorded arrival ends at " << now << " ns at node " << rx);
        // The interference is piecewise constant between the starts and ends of the
        // others; its maximum over the frame is at one of those instants.
        std::vector<std::pair<int64_t, double>> steps;
        for (const auto& a : q)
        {
            if (&a != f && a.startNs < f->endNs && a.endNs > f->startNs)
            {
                steps.emplace_back(std::max(a.startNs, f->startNs), a.mw);
                steps.emplace_back(a.endNs, -a.mw);
            }
        }
        std::sort(steps.begin(), steps.end());
        double level = 0.0, worst = 0.0;
        for (const auto& [t, d] : steps)
        {
            level += d;
            if (t < f->endNs)
            {
                worst = std::max(worst, level);
            }
        }
        return f->mw / (m_noiseMw + worst) >= m_thresholdLinear;
    }

    double m_thresholdLinear = 1.0;
    double m_noiseMw = 0.0;
    bool m_stock = false;
    mutable int64_t m_decidedAt = -1;
    mutable uint32_t m_decidedRx = 0;
    mutable bool m_decided = false;
};

/// Each decode at a receiver: (receiver, origin, message id), in decode order.
std::vector<uint32_t> g_rx, g_origin, g_msg;
uint64_t g_txBegin = 0;
std::vector<double> g_txStart; ///< transmission start instants [s]
std::vector<uint32_t> g_txOrigin, g_txMsg; ///< what started then

void
OnReceive(Ptr<NetDevice> dev,
          Ptr<const Packet> p,
          uint16_t,
          const Address&,
          const Address&,
          NetDevice::PacketType)
{
    uint8_t head[8];
    p->CopyData(head, 8);
    uint32_t origin, msg;
    std::memcpy(&origin, head, 4);
    std::memcpy(&msg, head + 4, 4);
    g_rx.push_back(dev->GetNode()->GetId());
    g_origin.push_back(origin);
    g_msg.push_back(msg);
}

void
Send(Ptr<NetDevice> dev, uint32_t origin, uint32_t msg, uint32_t payloadBytes)
{
    std::vector<uint8_t> buf(payloadBytes, 0);
    std::memcpy(buf.data(), &origin, 4);
    std::memcpy(buf.data() + 4, &msg, 4);
    dev->Send(Create<Packet>(buf.data(), payloadBytes), Mac48Address::GetBroadcast(), 0x88b5);
}

void
OnTxBegin(Ptr<const Packet> p, double)
{
    ++g_txBegin;
    // The MPDU: a 24-byte MAC header, the 8-byte LLC/SNAP header, then the payload.
    uint8_t head[40];
    p->CopyData(head, 40);
    uint32_t origin, msg;
    std::memcpy(&origin, head + 32, 4);
    std::memcpy(&msg, head + 36, 4);
    g_txOrigin.push_back(origin);
    g_txMsg.push_back(msg);
    g_txStart.push_back(Simulator::Now().GetSeconds());
}

/// Transmissions that started less than `windowS` after another one.
uint64_t
StartsWithin(double windowS)
{
    uint64_t n = 0;
    for (size_t k = 1; k < g_txStart.size(); ++k)
    {
        n += g_txStart[k] - g_txStart[k - 1] < windowS;
    }
    return n;
}

struct Setup
{
    std::vector<double> x, y;           ///< positions [m]
    std::vector<uint32_t> sOrigin, sMsg; ///< beacon schedule: origin, message id
    std::vector<double> sTime;          ///< generation instants [s]
    double duration = 10.0;             ///< simulated time [s]
    uint32_t payloadBytes = 264;        ///< payload; the PSDU adds 36 bytes
    double txPowerDbm = 20.0;
    double noiseFigureDb = 5.0;
    double lockDbm = -95.7;             ///< decode sensitivity: noise floor + SNR threshold
    double sinrThresholdDb = 5.0;
    double edThresholdDbm = -65.0;
    double ccaSensitivityDbm = -65.0;   ///< busy for a PPDU whose header was not decoded
    double slotUs = 10.0;
    double sifsUs = 32.0;
    bool nakagami = false;
    bool nist = false;
    bool stockSinr = false;             ///< judge ns-3's own chunk SINR (see ThresholdErrorModel)
    uint32_t seed = 1;
};

/// The airtime of a PSDU of `psduBytes` at 6 Mb/s over 10 MHz [s].
double
Airtime(uint32_t psduBytes)
{
    WifiTxVector v;
    v.SetMode(WifiMode("OfdmRate6MbpsBW10MHz"));
    v.SetChannelWidth(MHz_u{10});
    return WifiPhy::CalculateTxDuration(psduBytes, v, WIFI_PHY_BAND_5GHZ).GetSeconds();
}

/// Runs the scenario; the decodes are in g_rx / g_origin / g_msg.
uint64_t
Run(const Setup& s)
{
    g_rx.clear();
    g_origin.clear();
    g_msg.clear();
    g_txBegin = 0;
    g_txStart.clear();
    g_txOrigin.clear();
    g_txMsg.clear();
    RngSeedManager::SetSeed(s.seed);
    RngSeedManager::SetRun(1);

    uint32_t n = s.x.size();
    NodeContainer nodes;
    nodes.Create(n);
    MobilityHelper mobility;
    Ptr<ListPositionAllocator> alloc = CreateObject<ListPositionAllocator>();
    for (uint32_t i = 0; i < n; ++i)
    {
        alloc->Add(Vector(s.x[i], s.y[i], 0.0));
    }
    mobility.SetPositionAllocator(alloc);
    mobility.SetMobilityModel("ns3::ConstantPositionMobilityModel");
    mobility.Install(nodes);

    Ptr<YansWifiChannel> channel = CreateObject<YansWifiChannel>();
    Ptr<MixtureLoss> loss = CreateObject<MixtureLoss>();
    Ptr<RecordingLoss> recorder = CreateObject<RecordingLoss>();
    if (s.nakagami)
    {
        Ptr<NakagamiPropagationLossModel> fading = CreateObject<NakagamiPropagationLossModel>();
        loss->SetNext(fading);
        fading->SetNext(recorder);
    }
    else
    {
        loss->SetNext(recorder);
    }
    g_arrivals.assign(n, {});
    g_airtimeNs = Seconds(Airtime(s.payloadBytes + 36)).GetNanoSeconds();
    channel->SetPropagationLossModel(loss);
    // At the speed of light. v2x-emu ignores the delay (at most 1.7 us across a 500 m
    // area), but with no delay at all frames sent in one slot arrive at one nanosecond,
    // and ns-3's interference helper then leaves one of them out of the other's
    // interference (measured: decodes at 0 dB SINR with a 5 dB threshold).
    channel->SetPropagationDelayModel(CreateObject<ConstantSpeedPropagationDelayModel>());

    YansWifiPhyHelper phy;
    phy.SetChannel(channel);
    phy.Set("ChannelSettings", StringValue("{172, 10, BAND_5GHZ, 0}"));
    phy.Set("TxPowerStart", DoubleValue(s.txPowerDbm));
    phy.Set("TxPowerEnd", DoubleValue(s.txPowerDbm));
    phy.Set("TxPowerLevels", UintegerValue(1));
    phy.Set("TxGain", DoubleValue(0));
    phy.Set("RxGain", DoubleValue(0));
    phy.Set("RxNoiseFigure", DoubleValue(s.noiseFigureDb));
    // Weak signals stay in the interference: nothing is cut below a sensitivity.
    phy.Set("RxSensitivity", DoubleValue(-200.0));
    phy.Set("CcaEdThreshold", DoubleValue(s.edThresholdDbm));
    phy.Set("CcaSensitivity", DoubleValue(s.ccaSensitivityDbm));
    phy.SetPreambleDetectionModel("ns3::ThresholdPreambleDetectionModel",
                                  "Threshold", DoubleValue(-100.0),
                                  "MinimumRssi", DoubleValue(s.lockDbm));
    // Through the helper: a model set on a PHY after installation does not reach the
    // interference helper that judges the frames.
    if (s.nist)
    {
        phy.SetErrorRateModel("ns3::NistErrorRateModel");
    }
    else
    {
        ThresholdErrorModel::GetTypeId(); // registers the name
        // ns-3's thermal noise over the 10 MHz channel, times the noise figure.
        double noiseMw = 1.3803e-23 * 290.0 * 10e6 * std::pow(10.0, s.noiseFigureDb / 10.0) * 1e3;
        phy.SetErrorRateModel("v2xval::ThresholdErrorModel",
                              "ThresholdLinear",
                              DoubleValue(std::pow(10.0, s.sinrThresholdDb / 10.0)),
                              "NoiseMw",
                              DoubleValue(noiseMw),
                              "StockSinr",
                              BooleanValue(s.stockSinr));
    }

    WifiHelper wifi;
    wifi.SetStandard(WIFI_STANDARD_80211p);
    wifi.SetRemoteStationManager("ns3::ConstantRateWifiManager",
                                 "DataMode", StringValue("OfdmRate6MbpsBW10MHz"),
                                 "ControlMode", StringValue("OfdmRate6MbpsBW10MHz"),
                                 "NonUnicastMode", StringValue("OfdmRate6MbpsBW10MHz"));
    WifiMacHelper mac;
    mac.SetType("ns3::AdhocWifiMac", "QosSupported", BooleanValue(false));
    NetDeviceContainer devices = wifi.Install(phy, mac, nodes);

    for (uint32_t i = 0; i < n; ++i)
    {
        Ptr<WifiNetDevice> dev = DynamicCast<WifiNetDevice>(devices.Get(i));
        Ptr<WifiPhy> p = dev->GetPhy();
        p->SetSlot(MicroSeconds(s.slotUs));
        p->SetSifs(MicroSeconds(s.sifsUs));
        p->TraceConnectWithoutContext("PhyTxBegin", MakeCallback(&OnTxBegin));
        nodes.Get(i)->RegisterProtocolHandler(MakeCallback(&OnReceive), 0x88b5, dev, false);
    }
    loss->AssignStreams(1000);
    wifi.AssignStreams(devices, 2000);

    for (size_t k = 0; k < s.sTime.size(); ++k)
    {
        Ptr<NetDevice> dev = devices.Get(s.sOrigin[k]);
        Simulator::Schedule(Seconds(s.sTime[k]), &Send, dev, s.sOrigin[k], s.sMsg[k], s.payloadBytes);
    }
    Simulator::Stop(Seconds(s.duration));
    Simulator::Run();
    Simulator::Destroy();
    return g_txBegin;
}

/// Writes the transmissions, one "start_s origin msg" line each.
void
WriteTransmissions(const std::string& path)
{
    std::ofstream out(path);
    out.precision(12);
    for (size_t k = 0; k < g_txStart.size(); ++k)
    {
        out << g_txStart[k] << ' ' << g_txOrigin[k] << ' ' << g_txMsg[k] << '\n';
    }
}

/// Writes the decodes, one "receiver origin msg" line each.
void
WriteDecodes(const std::string& path)
{
    std::ofstream out(path);
    for (size_t k = 0; k < g_rx.size(); ++k)
    {
        out << g_rx[k] << ' ' << g_origin[k] << ' ' << g_msg[k] << '\n';
    }
}

} // namespace v2xval
